import type { AppState } from "../model/state";
import { digest } from "../store/digest";
import { AttributeConfig, OBSERVED_ATTRIBUTES } from "./attribute-config";
import { initialState } from "./page-shared";

/** Attributes that only say how the applet looks or behaves, not what it starts with. */
const PRESENTATION = new Set(["controls", "theme", "remember"]);

/** The attributes that say what an applet starts with (its curve, view, options, locks). */
export const SHAPING_ATTRIBUTES: readonly string[] = OBSERVED_ATTRIBUTES.filter((name) => !PRESENTATION.has(name));

/**
 * A digest of the page's own description of the applet (its shaping attributes, names and
 * values): an instructor who edits the page changes it, so work saved under the old page is not
 * shown on the new one.
 */
export function attributeFingerprint(el: Element): string {
  const parts = SHAPING_ATTRIBUTES.map((name) => `${name}=${el.getAttribute(name) ?? "\u0000"}`);
  return digest(parts.join("\u0001"));
}

/**
 * The state the element's attributes describe — what the page shows before the reader changes
 * anything — found by applying them, in the element's own attribute order (as its upgrade did),
 * to a fresh start on a scratch copy; `fit`: whether the view is to be fitted to the stage (no
 * `view` or `state` attribute fixes it).
 */
export function attributeState(el: Element): { state: AppState; fit: boolean } {
  let state = initialState();
  let fit = true;
  const scratch = new AttributeConfig(
    {
      state: () => state,
      replace: (next, opts) => {
        state = next;
        if (opts?.fit !== undefined) fit = opts.fit;
      },
      optionsChanged: () => {},
      attribute: (name) => el.getAttribute(name),
    },
    document.createElement("div"),
  );
  for (const { name, value } of [...el.attributes]) if (OBSERVED_ATTRIBUTES.includes(name)) scratch.apply(name, value);
  return { state, fit };
}
