import type { Ctx2D } from "../../../src/view/ctx";

/** One recorded call or property assignment on the fake context. */
export interface Op {
  name: string;
  args: unknown[];
  /** Style in effect when the call was made. */
  strokeStyle: string;
  fillStyle: string;
  dash: number[];
}

/**
 * A recording Ctx2D: every method call and property assignment is logged with the style state
 * at that moment; save/restore keep a style stack like the real canvas.
 */
export function recordingCtx(): { ctx: Ctx2D; ops: Op[] } {
  const ops: Op[] = [];
  type State = Record<string, unknown> & { dash: number[] };
  let state: State = {
    strokeStyle: "#000000",
    fillStyle: "#000000",
    lineWidth: 1,
    globalAlpha: 1,
    font: "10px sans-serif",
    textAlign: "start",
    textBaseline: "alphabetic",
    lineCap: "butt",
    lineJoin: "miter",
    dash: [],
  };
  const stack: State[] = [];
  const log = (name: string, args: unknown[]): void => {
    ops.push({ name, args, strokeStyle: String(state.strokeStyle), fillStyle: String(state.fillStyle), dash: [...state.dash] });
  };
  const methods: Record<string, (...a: unknown[]) => unknown> = {
    save: () => void stack.push({ ...state, dash: [...state.dash] }),
    restore: () => {
      const s = stack.pop();
      if (s) state = s;
    },
    setLineDash: (d) => {
      state.dash = [...(d as number[])];
    },
    measureText: (t) => ({ width: String(t).length * 7 }),
  };
  const ctx = new Proxy({} as Record<string, unknown>, {
    get(_t, prop: string) {
      if (prop in state && prop !== "dash") return state[prop];
      return (...args: unknown[]) => {
        log(prop, args);
        return methods[prop]?.(...args);
      };
    },
    set(_t, prop: string, value: unknown) {
      log("set:" + prop, [value]);
      state[prop] = value;
      return true;
    },
  });
  return { ctx: ctx as unknown as Ctx2D, ops };
}

/** All numbers passed to the context (arguments and numeric property values, dash entries included). */
export function numbersIn(ops: readonly Op[]): number[] {
  const out: number[] = [];
  const walk = (v: unknown): void => {
    if (typeof v === "number") out.push(v);
    else if (Array.isArray(v)) v.forEach(walk);
  };
  for (const op of ops) walk(op.args);
  return out;
}
