import { knotsFromHandles } from "../core/index";
import type { Knot } from "../core/index";
import {
  parseBasisAttr,
  parseControlsAttr,
  parseCubicAttr,
  parseHandlesAttr,
  parseKnotsAttr,
  parseLockedAttr,
  parseModeAttr,
  parseReadonlyAttr,
  parseRememberAttr,
  parseSepticAttr,
  parseStateAttr,
  parseThemeAttr,
  parseViewAttr,
} from "../model/attributes";
import type { ControlsMode, Theme } from "../model/attributes";
import { defaultBasis, defaultKnots, defaultState } from "../model/defaults";
import { setBasis, setCubic, setMode, setView } from "../model/commands";
import { replaceCurve } from "../model/mode";
import { handleKey } from "../model/handles";
import type { Result } from "../model/result";
import type { AppState, HandleId, Mode } from "../model/state";
import { setFlag, setText } from "../dom/elements";


/** What the attribute layer needs from the element, as closures (like PanelHost). */
export interface AttributeHost {
  /** The current state (read only). */
  state(): AppState;
  /** Replaces the state: no undo step, no event; `fit` re-frames the view on it (false: the view stays as given, even at start-up). */
  replace(next: AppState, opts?: { fit?: boolean }): void;
  /** Theme and options changed: restyle and redraw. */
  optionsChanged(): void;
  /** The element's attribute `name`, or null. */
  attribute(name: string): string | null;
}

/** Each attribute the element reads, with its parser; all optional and live. */
const PARSERS: Record<string, (value: string) => Result<unknown>> = {
  handles: parseHandlesAttr,
  knots: parseKnotsAttr,
  mode: parseModeAttr,
  basis: parseBasisAttr,
  cubic: parseCubicAttr,
  septic: parseSepticAttr,
  readonly: parseReadonlyAttr,
  locked: parseLockedAttr,
  controls: parseControlsAttr,
  view: parseViewAttr,
  theme: parseThemeAttr,
  state: parseStateAttr,
  remember: parseRememberAttr,
};

/** The attributes the element reads; all optional and live. */
export const OBSERVED_ATTRIBUTES = Object.keys(PARSERS);

/** A curve read from the `handles` or `knots` attribute. */
interface Curve {
  mode: Mode;
  knots: Knot[];
}

/**
 * Applies the element's attributes. A bad value shows a short message in the element's alert
 * (naming the attribute and what it expected) and changes nothing: the applet stays as it was
 * (at start-up, the default); nothing is thrown into the page.
 */
export class AttributeConfig {
  readonly: boolean = false;
  locked = new Set<string>();
  controls: ControlsMode = "full";
  /** The `theme` attribute; null (absent or bad): follow the host page's color-scheme. */
  theme: Theme | null = null;
  readonly #errors = new Map<string, string>();
  #lastRead: { parse: unknown; value: string; result: Result<unknown> } | null = null;

  constructor(private readonly host: AttributeHost, private readonly alert: HTMLElement) {}

  /** Whether the handle cannot be moved (the `locked` attribute). */
  isLocked(id: HandleId): boolean {
    return this.locked.has(handleKey(id));
  }

  /** Applies one attribute's new value (null: removed → default; bad: shown in the alert, nothing changes). */
  apply(name: string, value: string | null): void {
    this.#errors.delete(name);
    this.#errors.delete(`property ${name}`);
    this.#lastRead = null;
    if (value !== null && this.#read(name, value, PARSERS[name]) === null) return this.#showErrors();
    const s = this.host.state();
    switch (name) {
      case "handles":
      case "knots":
        this.#applyCurve(name, value);
        break;
      case "mode":
        this.host.replace(setMode(s, this.#modeAttr(this.host.attribute("knots") !== null ? "piecewise" : "segment", true)), {
          fit: this.#autoFit(),
        });
        break;
      case "basis": {
        const quintic = this.#read(name, value, parseBasisAttr) ?? defaultBasis().quintic;
        // "none": no plot, unless the cubic or septic basis is shown there
        this.host.replace(setBasis(s, { quintic, visible: quintic.includes(true) || s.basis.cubic || s.basis.septic }));
        break;
      }
      case "cubic": {
        const cubic = this.#read(name, value, parseCubicAttr) ?? false;
        this.host.replace(setBasis(setCubic(s, cubic), cubic ? { visible: true } : {}));
        break;
      }
      case "septic": {
        const septic = this.#read(name, value, parseSepticAttr) ?? false;
        this.host.replace(setBasis(s, septic ? { septic, visible: true } : { septic }));
        break;
      }
      case "view": {
        const view = this.#read(name, value, parseViewAttr);
        // The view the page asks for is the view shown: no fit at start-up either.
        if (view) this.host.replace(setView(s, view), { fit: false });
        else this.host.replace(s, { fit: true });
        break;
      }
      case "readonly":
        this.readonly = this.#read(name, value, parseReadonlyAttr) ?? false;
        this.host.optionsChanged();
        break;
      case "locked":
        this.locked = this.#read(name, value, parseLockedAttr) ?? new Set();
        this.host.optionsChanged();
        break;
      case "controls":
        this.controls = this.#read(name, value, parseControlsAttr) ?? "full";
        this.host.optionsChanged();
        break;
      case "state": {
        if (value === null) {
          this.#applyWithoutState();
          break;
        }
        const next = this.#read(name, value, parseStateAttr);
        if (next) this.host.replace(next, { fit: false });
        break;
      }
      case "theme":
        this.theme = this.#read(name, value, parseThemeAttr);
        this.host.optionsChanged();
        break;
    }
    this.#lastRead = null;
    this.#showErrors();
  }

  /** A property set to a value no attribute text can carry (`message`, shown like a bad attribute's); null clears it. */
  reject(name: string, message: string | null): void {
    if (message === null && !this.#errors.delete(`property ${name}`)) return;
    if (message !== null) this.#errors.set(`property ${name}`, message);
    this.#showErrors();
  }

  /**
   * `state` removed: the applet becomes what its other attributes describe, as if it had been
   * written without `state` (the default state, then the curve, basis, cubic, septic and view attributes).
   */
  #applyWithoutState(): void {
    this.host.replace(defaultState(), { fit: true });
    this.#applyCurve("handles", this.host.attribute("handles"));
    for (const name of ["basis", "cubic", "septic", "view"]) {
      const value = this.host.attribute(name);
      if (value !== null) this.apply(name, value);
    }
  }

  /**
   * `handles` or `knots` changed. The changed attribute wins when it is valid; when it is
   * removed or bad, the other one (if present and valid) or the default segment takes over.
   * A present `mode` attribute applies on top (knots + mode="segment" edits the first segment).
   */
  #applyCurve(name: "handles" | "knots", value: string | null): void {
    const s = this.host.state();
    const other = name === "handles" ? "knots" : "handles";
    const curve = this.#curve(name, value, true) ?? this.#curve(other, this.host.attribute(other), false);
    const mode = curve?.mode ?? "segment";
    const knots = curve?.knots ?? defaultKnots();
    this.host.replace(setMode(replaceCurve(s, mode, knots), this.#modeAttr(mode, false)), { fit: this.#autoFit() });
  }

  /** The curve an attribute describes; a bad value is recorded as an error only when `report`. */
  #curve(name: "handles" | "knots", value: string | null, report: boolean): Curve | null {
    if (value === null) return null;
    if (name === "handles") {
      const q = this.#read(name, value, parseHandlesAttr, report);
      return q ? { mode: "segment", knots: knotsFromHandles(q) } : null;
    }
    const knots = this.#read(name, value, parseKnotsAttr, report);
    return knots ? { mode: "piecewise", knots } : null;
  }

  /** The `mode` attribute's mode, or `fallback` when it is absent (or bad). */
  #modeAttr(fallback: Mode, report: boolean): Mode {
    const value = this.host.attribute("mode");
    if (value === null) return fallback;
    return this.#read("mode", value, parseModeAttr, report) ?? fallback;
  }

  /** Re-frame after a curve change unless a valid `view` attribute fixes the view. */
  #autoFit(): boolean {
    const view = this.host.attribute("view");
    return view === null || !parseViewAttr(view).ok;
  }

  /** Parses a present attribute; returns null when it is bad (recording its error when `report`) or absent. */
  #read<T>(name: string, value: string | null, parse: (v: string) => Result<T>, report = true): T | null {
    if (value === null) return null;
    // within one apply(), the value is checked before it is used: the second read (a long chain's
    // state) takes the first's result; apply() forgets it at its start and end
    const last = this.#lastRead;
    const r = last?.parse === parse && last.value === value ? (last.result as Result<T>) : parse(value);
    this.#lastRead = { parse, value, result: r };
    if (r.ok) return r.value;
    if (report) this.#errors.set(name, `Attribute ${r.error}; ignored, nothing changed.`);
    return null;
  }

  #showErrors(): void {
    const text = [...this.#errors.values()].join(" ");
    setText(this.alert, text);
    setFlag(this.alert, "hidden", text === "");
  }
}
