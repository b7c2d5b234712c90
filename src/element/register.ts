import { QuinticHermiteApplet } from "./applet-element";

/** Defines <quintic-hermite-applet> once (safe to load the module twice). */
export function defineQuinticHermiteApplet(name = "quintic-hermite-applet"): void {
  if (!customElements.get(name)) customElements.define(name, QuinticHermiteApplet);
}

defineQuinticHermiteApplet();

export { QuinticHermiteApplet };
