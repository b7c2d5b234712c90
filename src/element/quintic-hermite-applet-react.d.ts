// JSX typings for <quintic-hermite-applet> in React 19 (dist/react.d.ts, the package's
// quintic-hermite-applet/react): `import type {} from "quintic-hermite-applet/react";` once, e.g.
// in src/vite-env.d.ts. React 19 sets each attribute as a property (the element has one of each
// name) and calls onInput / onChange with React's event; `event.nativeEvent.detail` is the state.
import type { DetailedHTMLProps, HTMLAttributes, SyntheticEvent } from "react";
import type { QuinticHermiteApplet, QuinticHermiteAppletProperties, QuinticHermiteState } from "./quintic-hermite-applet.js";

/** React's event for the applet's `input` (a handle moving) and `change` (an edit ended). */
export type QuinticHermiteAppletReactEvent = SyntheticEvent<QuinticHermiteApplet, CustomEvent<QuinticHermiteState>>;

/** The props of <quintic-hermite-applet> in JSX: React's HTML props, the applet's properties and its events. */
export type QuinticHermiteAppletJsxProps = Omit<DetailedHTMLProps<HTMLAttributes<QuinticHermiteApplet>, QuinticHermiteApplet>, "onChange" | "onInput"> &
  QuinticHermiteAppletProperties & {
    onInput?: (event: QuinticHermiteAppletReactEvent) => void;
    onChange?: (event: QuinticHermiteAppletReactEvent) => void;
  };

declare module "react" {
  namespace JSX {
    interface IntrinsicElements {
      "quintic-hermite-applet": QuinticHermiteAppletJsxProps;
    }
  }
}
