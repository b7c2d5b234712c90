import { defaultState } from "../model/defaults";
import type { AppState } from "../model/state";
import stylesText from "./styles.css?inline";
import exercisesCss from "./exercises/exercises.css?inline";
import explainCss from "./explain.css?inline";

/**
 * What every applet on a page shares, built once by the first that needs it: the constructed
 * style sheet (adopted by each shadow root) and the starting state. Nine applets on the lesson
 * used to build nine of each; the state is immutable, so one copy serves them all.
 */
let sheet: CSSStyleSheet | null = null;
let initial: AppState | null = null;

/** The applet's styles (styles.css, the exercises' and the explaining views'), one CSSStyleSheet per page. */
export function styleSheet(): CSSStyleSheet {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(`${stylesText}\n${exercisesCss}\n${explainCss}`);
  }
  return sheet;
}

/**
 * defaultState(), computed once per page (its fitted view costs a bounds search) and deeply
 * frozen: every applet on the page starts from this one object, so a write into it would be a
 * bug that leaks between applets — frozen, it throws where it happens instead.
 */
export function initialState(): AppState {
  return (initial ??= deepFreeze(defaultState()));
}

function deepFreeze<T>(value: T): T {
  if (value && typeof value === "object" && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const v of Object.values(value)) deepFreeze(v);
  }
  return value;
}
