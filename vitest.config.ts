import { defineConfig } from "vitest/config";

// Unit tests only: Playwright's specs live in tests/e2e and are run by `playwright test`.
export default defineConfig({
  test: {
    include: ["tests/unit/**/*.test.ts"],
    environment: "node",
    // Property tests run hundreds of cases; on a loaded 2-core machine 5 s is not enough.
    // Tests assert results, never speed.
    testTimeout: 30_000,
  },
});
