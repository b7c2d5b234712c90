import type { Knot } from "../../core/index";
import { shortestAccelerationCommand } from "../../model/commands";
import { h, setFlag, setText } from "../../dom/elements";
import { toolButton } from "../layout";
import type { PanelHost } from "../panel-host";
import { num, vec } from "./format";
import { buttonRow, subsection, type ExerciseSection } from "./section";
import { LengthLandscape } from "./length-landscape";

/**
 * Exercise 5: the arc length, live; "Shortest a0" / "Shortest a1" set that end acceleration to
 * the value that makes the segment shortest (all else fixed), and report the length before and
 * after ("Length 2.4786 → 2.4589") while the curve is still the one they made.
 */
export class ShortestSection implements ExerciseSection {
  readonly root: HTMLElement;
  private readonly length = h("p", { class: "readout ex-length" });
  private readonly result = h("p", { class: "readout ex-result", role: "status" });
  private readonly a0 = toolButton("Shortest a0", "Set a0 to the value that makes the curve shortest, all else fixed");
  private readonly a1 = toolButton("Shortest a1", "Set a1 to the value that makes the curve shortest, all else fixed");
  private shownKnots: readonly Knot[] | null = null;
  /** The knots the last result produced; the result line is cleared once the curve changes. */
  private resultKnots: readonly Knot[] | null = null;
  /** Exercise 5's landscape: the length over a0 (issue 28). */
  private readonly map: LengthLandscape;

  constructor(private readonly host: PanelHost) {
    this.a0.addEventListener("click", () => this.run("a0"));
    this.a1.addEventListener("click", () => this.run("a1"));
    this.root = subsection("Shortest curve", "ex-shortest", "Exercise 5: keep everything but one end acceleration, and choose it to make the curve as short as possible.", [
      this.length,
      buttonRow([this.a0, this.a1]),
      this.result,
    ]);
    this.map = new LengthLandscape(host);
    this.root.append(this.map.root);
  }

  private run(which: "a0" | "a1"): void {
    if (this.host.readonly()) return;
    const r = shortestAccelerationCommand(this.host.state(), which);
    if (!Number.isFinite(r.before)) {
      setText(this.result, "The shortest acceleration could not be computed for this curve.");
      return;
    }
    const a = r.state.knots[r.knot].a;
    const where = this.host.state().mode === "piecewise" ? ` (segment ${r.segment}, knot ${r.knot})` : "";
    this.resultKnots = r.state.knots;
    this.host.commit(r.state, "change");
    setText(this.result, `${which} = ${vec(a)}${where}. Length ${num(r.before, 5)} → ${num(r.after, 5)}`);
  }

  update(): void {
    const s = this.host.state();
    const ro = this.host.readonly();
    setFlag(this.a0, "disabled", ro || this.host.isLocked({ knot: 0, kind: "a" }));
    setFlag(this.a1, "disabled", ro || this.host.isLocked({ knot: 1, kind: "a" }));
    this.map.update();
    if (s.knots === this.shownKnots) return;
    this.shownKnots = s.knots;
    const spline = this.host.spline();
    if (s.mode === "piecewise") {
      const i = spline.segmentIndex(s.t);
      setText(this.length, `Arc length: ${num(spline.arcLength(), 6)} (segment ${i}: ${num(spline.arcLength(s.knots[i].t, s.knots[i + 1].t), 6)})`);
    } else {
      setText(this.length, `Arc length: ${num(spline.arcLength(), 6)}`);
    }
    if (this.resultKnots !== null && s.knots !== this.resultKnots) {
      this.resultKnots = null;
      setText(this.result, "");
    }
  }
}
