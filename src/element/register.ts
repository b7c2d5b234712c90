import { QuinticHermiteApplet } from "./applet-element";

/**
 * Defines <quintic-hermite-applet> once (safe to load the script twice); does nothing where there
 * is no `customElements` (server-side rendering in Node).
 */
export function defineQuinticHermiteApplet(name = "quintic-hermite-applet"): void {
  if (typeof customElements !== "undefined" && !customElements.get(name)) customElements.define(name, QuinticHermiteApplet);
}

defineQuinticHermiteApplet();

export { QuinticHermiteApplet };
