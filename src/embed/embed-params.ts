import { parseBasisAttr, parseControlsAttr } from "../model/attributes";
import type { Result } from "../model/result";

/** The page URL's parameters that set the applet's attributes of the same name (an iframe's `?embed&controls=minimal&basis=0,5`). */
const PARAMS: Record<string, (value: string) => Result<unknown>> = {
  controls: parseControlsAttr,
  basis: parseBasisAttr,
};

/**
 * Reads `controls` and `basis` from a page URL's query (`search`), checked as the element checks
 * its attributes: the good ones as [attribute, value] pairs, each bad one (or one given twice) as
 * a message naming the parameter and what it expected; a bad one is left out, so the applet keeps
 * its default.
 */
export function readEmbedParams(search: string): { attributes: [string, string][]; errors: string[] } {
  const query = new URLSearchParams(search);
  const attributes: [string, string][] = [];
  const errors: string[] = [];
  for (const [name, parse] of Object.entries(PARAMS)) {
    const values = query.getAll(name);
    if (values.length === 0) continue;
    if (values.length > 1) {
      errors.push(`Link parameter ${name}: given ${values.length} times; ignored, the default kept.`);
      continue;
    }
    const r = parse(values[0]);
    if (r.ok) attributes.push([name, values[0]]);
    else errors.push(`Link parameter ${r.error}; ignored, the default kept.`);
  }
  return { attributes, errors };
}

/**
 * Applies the URL's `controls` and `basis` to `applet` as its attributes (when the page opens; the
 * state from the link or saved work is already in place, and `basis` then chooses what it plots)
 * and shows any bad one in `alert` (a role="alert" box above the applet), which stays hidden otherwise.
 */
export function applyEmbedParams(applet: HTMLElement, search: string, alert: HTMLElement): void {
  const { attributes, errors } = readEmbedParams(search);
  for (const [name, value] of attributes) applet.setAttribute(name, value);
  alert.textContent = errors.join(" ");
  alert.hidden = errors.length === 0;
}
