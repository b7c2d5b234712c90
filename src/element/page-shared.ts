import { defaultState } from "../model/defaults";
import type { AppState } from "../model/state";
import stylesText from "./styles.css?inline";
import exercisesCss from "./exercises/exercises.css?inline";
import accessCss from "./access.css?inline";
import explainCss from "./explain.css?inline";

/**
 * What every applet on a page shares, built once by the first that needs it: the constructed
 * style sheet (adopted by each shadow root) and the starting state. Nine applets on the lesson
 * used to build nine of each; the state is immutable, so one copy serves them all.
 */
const sheets = new WeakMap<Document, CSSStyleSheet>();
let initial: AppState | null = null;

/**
 * The applet's styles (styles.css, the exercises', the accessibility tools' and the explaining views'), one CSSStyleSheet per document, built in
 * that document's realm (a shadow root can only adopt a sheet of its own document: an applet
 * moved into an iframe needs the iframe's). null for a document with no window.
 */
export function styleSheet(doc: Document = document): CSSStyleSheet | null {
  let sheet = sheets.get(doc);
  if (!sheet) {
    const Sheet = doc.defaultView?.CSSStyleSheet;
    if (!Sheet) return null;
    sheet = new Sheet();
    sheet.replaceSync(`${stylesText}\n${exercisesCss}\n${accessCss}\n${explainCss}`);
    sheets.set(doc, sheet);
  }
  return sheet;
}

/** Gives `root` the style sheet of the document it is in now (on creation, and after a move to another document). */
export function adoptStyles(root: ShadowRoot): void {
  const sheet = styleSheet(root.ownerDocument);
  if (sheet && root.adoptedStyleSheets[0] !== sheet) root.adoptedStyleSheets = [sheet];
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
