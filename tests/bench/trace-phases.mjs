/**
 * Where a page's main thread spent a window of a Chromium trace, by kind of work: each trace
 * event's self time (its duration less its children's) counted once, under the first kind its
 * name or its nearest ancestor's name belongs to, as DevTools' summary counts them.
 */

/** Kinds of main-thread work, each a test on a trace event's name (the first that matches wins). */
export const KINDS = [
  ["parse HTML", /^ParseHTML$|HTMLDocumentParser/],
  ["compile script", /^v8\.compile|^V8\.Compile|^v8\.parse|CompileScript|CompileCode|^V8\.Parse/],
  ["garbage collection", /GC|^V8\.GC/],
  ["style (recalc, sheets)", /^UpdateLayoutTree$|^RecalculateStyles$|^ParseAuthorStyleSheet$|StyleRecalc/],
  ["layout", /^Layout$|^UpdateLayer|IntersectionObserver/],
  ["paint, layerize, commit", /^Paint$|^PrePaint$|^Layerize$|^Commit$|^CompositeLayers$|^PaintImage$|^Decode/],
  ["script (JS; split below)", /^EvaluateScript$|^v8\.run$|^v8\.evaluateModule$|^FunctionCall$|^v8\.call|^FireAnimationFrame$|^TimerFire$|^EventDispatch$|^RunMicrotasks$|^v8\.newInstance$|^V8\.(StackGuard|HandleInterrupts|InvokeApiInterruptCallbacks|BytecodeBudget)/],
  ["profiler (measurement overhead)", /^CpuProfiler/],
  ["loading the document", /^DocumentLoader|^NavigationBodyLoader|^LocalWindowProxy|^DecodedDataDocumentParser/],
];

/** What no kind claims: the scheduler's task bookkeeping, IPC messages. */
const OTHER = "other (task overhead, IPC)";

/** The kind of an event name (undefined when none matches). */
function kindOf(name) {
  return KINDS.find(([, re]) => re.test(name))?.[0];
}

/**
 * Milliseconds of main-thread work by kind between trace times `t0` and `t1` (µs) for the
 * complete ("X") events of thread `pid`/`tid`, under OTHER what no kind claims, and `busy`, the
 * sum of all. Events that start in the window are counted whole.
 */
export function mainThreadPhases(events, pid, tid, t0, t1) {
  const xs = events.filter((e) => e.pid === pid && e.tid === tid && e.ph === "X" && e.dur > 0 && e.ts >= t0 && e.ts < t1).sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  const out = Object.fromEntries([...KINDS.map(([k]) => [k, 0]), [OTHER, 0]]);
  const stack = []; // open events: {end, kind, self}
  const close = (until) => {
    while (stack.length && stack.at(-1).end <= until) {
      const top = stack.pop();
      out[top.kind] += top.self / 1000;
    }
  };
  for (const e of xs) {
    close(e.ts);
    const parent = stack.at(-1);
    if (parent) parent.self -= Math.min(e.dur, parent.end - e.ts);
    stack.push({ end: e.ts + e.dur, kind: kindOf(e.name) ?? parent?.kind ?? OTHER, self: e.dur });
  }
  close(Infinity);
  out.busy = Object.values(out).reduce((a, b) => a + b, 0);
  return out;
}
