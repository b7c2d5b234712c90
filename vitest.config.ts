import { defineConfig } from "vitest/config";

// Unit tests only: Playwright's specs live in tests/e2e and are run by `playwright test`.
export default defineConfig({
  test: {
    include: ["tests/unit/**/*.test.ts"],
    environment: "node",
  },
});
