import { knotsFromHandles } from "../core/index";
import {
  parseBasisAttr,
  parseControlsAttr,
  parseCubicAttr,
  parseHandlesAttr,
  parseKnotsAttr,
  parseLockedAttr,
  parseModeAttr,
  parseReadonlyAttr,
  parseThemeAttr,
  parseViewAttr,
} from "../model/attributes";
import type { ControlsMode, Theme } from "../model/attributes";
import { defaultBasis, defaultKnots } from "../model/defaults";
import { setBasis, setCubic, setMode, setView } from "../model/commands";
import { handleKey } from "../model/handles";
import type { Result } from "../model/result";
import type { AppState, HandleId } from "../model/state";
import { setText } from "./dom";

/** The attributes the element reads; all optional and live. */
export const OBSERVED_ATTRIBUTES = ["handles", "knots", "mode", "basis", "cubic", "readonly", "locked", "controls", "view", "theme"];

/** What the attribute layer needs from the element. */
export interface AttributeHost {
  currentState(): AppState;
  replaceState(next: AppState, opts?: { fit?: boolean }): void;
  optionsChanged(): void;
  hasAttribute(name: string): boolean;
}

/**
 * Applies the element's attributes. A bad value shows a short message in the element's alert
 * (naming the attribute and what it expected) and that attribute falls back to its default;
 * nothing is thrown into the page.
 */
export class AttributeConfig {
  readonly: boolean = false;
  locked = new Set<string>();
  controls: ControlsMode = "full";
  theme: Theme = "auto";
  private readonly errors = new Map<string, string>();

  constructor(private readonly host: AttributeHost, private readonly alert: HTMLElement) {}

  /** Whether the handle cannot be moved (the `locked` attribute). */
  isLocked(id: HandleId): boolean {
    return this.locked.has(handleKey(id));
  }

  /** Applies one attribute's new value (null: removed → default). */
  apply(name: string, value: string | null): void {
    this.errors.delete(name);
    const s = this.host.currentState();
    const fit = !this.host.hasAttribute("view");
    switch (name) {
      case "handles": {
        const q = this.read(name, value, parseHandlesAttr);
        const knots = q ? knotsFromHandles(q) : defaultKnots();
        this.host.replaceState(setMode({ ...s, mode: "segment", chain: null, knots, t: clampT(s.t, 0, 1) }, "segment"), { fit });
        break;
      }
      case "knots": {
        const knots = this.read(name, value, parseKnotsAttr);
        if (knots) this.host.replaceState({ ...s, mode: "piecewise", chain: null, knots, t: clampT(s.t, knots[0].t, knots[knots.length - 1].t) }, { fit });
        else if (value !== null) this.host.replaceState({ ...s, mode: "segment", chain: null, knots: defaultKnots(), t: 0.5 }, { fit });
        break;
      }
      case "mode": {
        const mode = this.read(name, value, parseModeAttr) ?? (this.host.hasAttribute("knots") ? "piecewise" : "segment");
        this.host.replaceState(setMode(s, mode), { fit });
        break;
      }
      case "basis": {
        const quintic = this.read(name, value, parseBasisAttr) ?? defaultBasis().quintic;
        this.host.replaceState(setBasis(s, { quintic }));
        break;
      }
      case "cubic":
        this.host.replaceState(setCubic(s, this.read(name, value, parseCubicAttr) ?? false));
        break;
      case "view": {
        const view = this.read(name, value, parseViewAttr);
        if (view) this.host.replaceState(setView(s, view));
        else this.host.replaceState(s, { fit: true });
        break;
      }
      case "readonly":
        this.readonly = this.read(name, value, parseReadonlyAttr) ?? false;
        this.host.optionsChanged();
        break;
      case "locked":
        this.locked = this.read(name, value, parseLockedAttr) ?? new Set();
        this.host.optionsChanged();
        break;
      case "controls":
        this.controls = this.read(name, value, parseControlsAttr) ?? "full";
        this.host.optionsChanged();
        break;
      case "theme":
        this.theme = this.read(name, value, parseThemeAttr) ?? "auto";
        this.host.optionsChanged();
        break;
    }
    this.showErrors();
  }

  /** Parses a present attribute; records its error and returns null when it is bad or absent. */
  private read<T>(name: string, value: string | null, parse: (v: string) => Result<T>): T | null {
    if (value === null) return null;
    const r = parse(value);
    if (r.ok) return r.value;
    this.errors.set(name, r.error);
    return null;
  }

  private showErrors(): void {
    const text = [...this.errors.values()].map((e) => `Attribute ${e}; using the default.`).join(" ");
    setText(this.alert, text);
    this.alert.hidden = text === "";
  }
}

function clampT(t: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, t));
}
