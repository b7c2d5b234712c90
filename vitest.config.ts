import { defineConfig } from "vitest/config";

// Unit tests only: Playwright's specs live in tests/e2e and are run by `playwright test`.
export default defineConfig({
  test: {
    include: ["tests/unit/**/*.test.ts"],
    environment: "node",
    // one fixed seed for every property test (random ones in `npm run test:fuzz`): tests/unit/setup/fast-check.ts
    setupFiles: ["tests/unit/setup/fast-check.ts"],
    // Property tests run hundreds of cases; on a loaded 2-core machine 5 s is not enough.
    // Tests assert results, never speed.
    testTimeout: 30_000,
  },
});
