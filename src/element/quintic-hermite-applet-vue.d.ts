// Vue 3 typings for <quintic-hermite-applet> (dist/vue.d.ts, the package's
// quintic-hermite-applet/vue): `import type {} from "quintic-hermite-applet/vue";` once, e.g. in
// src/env.d.ts, types the tag in templates (vue-tsc) and render functions. Vue sets each
// attribute as a property (the element has one of each name); tell its compiler the tag is a
// custom element (compilerOptions.isCustomElement). @change / @input get the CustomEvent.
import type { DefineComponent } from "vue";
import type { QuinticHermiteAppletProperties, QuinticHermiteState } from "./quintic-hermite-applet.js";

/** The props of <quintic-hermite-applet> in a Vue template: the applet's properties and its events. */
export type QuinticHermiteAppletVueProps = QuinticHermiteAppletProperties & {
  onInput?: (event: CustomEvent<QuinticHermiteState>) => void;
  onChange?: (event: CustomEvent<QuinticHermiteState>) => void;
};

declare module "vue" {
  interface GlobalComponents {
    "quintic-hermite-applet": DefineComponent<QuinticHermiteAppletVueProps>;
  }
}
