import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test, vi } from "vitest";
import * as cmd from "../../../src/model/commands";
import { handleIds } from "../../../src/model/handles";
import { parseState } from "../../../src/model/parse-state";
import type { AppState } from "../../../src/model/state";
import { PROPERTY_TIMEOUT, deepFreeze, expectValidState, stateArb, vec2Arb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

type Step = (s: AppState) => AppState;

const num = fc.double({ min: -1e12, max: 1e12 });
const stepArb: fc.Arbitrary<Step> = fc.oneof(
  fc.tuple(fc.nat(), vec2Arb).map(([i, p]): Step => (s) => { const ids = handleIds(s); return cmd.moveHandle(s, ids[i % ids.length], p); }),
  fc.tuple(fc.nat(), fc.constantFrom("p" as const, "v" as const, "a" as const), num, num).map(([i, f, x, y]): Step => (s) => cmd.setKnotValue(s, i % s.knots.length, f, [x, y])),
  fc.constantFrom<"segment" | "piecewise">("segment", "piecewise").map((m): Step => (s) => cmd.setMode(s, m)),
  fc.constant<Step>(cmd.addSegment),
  fc.constant<Step>(cmd.removeSegment),
  fc.nat().map((i): Step => (s) => cmd.removeKnot(s, i % s.knots.length)),
  vec2Arb.map((p): Step => (s) => cmd.appendKnotAt(s, p)),
  fc.double({ min: 0, max: 1, noNaN: true }).map((f): Step => (s) => {
    const r = cmd.splitSegment(s, s.knots[0].t + f * (s.knots[s.knots.length - 1].t - s.knots[0].t));
    return r.ok ? r.value : s;
  }),
  fc.tuple(fc.nat(), num).map(([i, t]): Step => (s) => { const r = cmd.setKnotTime(s, i % s.knots.length, t); return r.ok ? r.value : s; }),
  fc.constantFrom("uniform" as const, "chord" as const).map((h): Step => (s) => cmd.spaceKnots(s, h)),
  num.map((t): Step => (s) => cmd.setCursor(s, t)),
  fc.boolean().map((b): Step => (s) => cmd.setMotion(cmd.setCubic(s, b), !b)),
  fc.nat(7).map((i): Step => (s) => cmd.toggleBasisFunction(s, i)),
  fc.tuple(num, num, num, num).map(([a, b, c, d]): Step => (s) => cmd.setView(s, { xmin: a, xmax: b, ymin: c, ymax: d })),
  fc.option(fc.double({ min: 0.1, max: 10, noNaN: true }), { nil: undefined }).map((r): Step => (s) => cmd.fitView(s, r)),
);

describe("commands", () => {
  test("any sequence keeps the state valid, parseable as is, and never mutates its input", () => {
    fc.assert(
      fc.property(stateArb, fc.array(stepArb, { maxLength: 15 }), (s0, steps) => {
        let s = deepFreeze(s0);
        for (const step of steps) {
          const before = JSON.stringify(s);
          const next = step(s);
          expect(JSON.stringify(s)).toBe(before);
          expectValidState(next);
          expect(parseState(next)).toEqual({ ok: true, value: JSON.parse(JSON.stringify(next)) });
          s = deepFreeze(next);
        }
      }),
      runs(100),
    );
  });
});
