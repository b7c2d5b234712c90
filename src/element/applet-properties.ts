import type { Knot, Vec2 } from "../core/index";
import type { ControlsMode, Theme } from "../model/attributes";
import type { AppState, Mode } from "../model/state";
import { OBSERVED_ATTRIBUTES } from "./attribute-config";

/**
 * HTMLElement where there is a DOM; during server-side rendering in Node (no DOM) a stand-in
 * class, so importing the element's module defines the class without throwing (it registers
 * nothing there: see register.ts).
 */
const ElementBase = (typeof HTMLElement === "undefined" ? class {} : HTMLElement) as typeof HTMLElement;

/** Where a property's bad value is reported (the element's alert), per element; null clears. */
const reporters = new WeakMap<object, (name: string, message: string | null) => void>();

/** Sends `el`'s property errors to `report` (the element calls it once, in its constructor). */
export function reportPropertyErrors(el: object, report: (name: string, message: string | null) => void): void {
  reporters.set(el, report);
}

/** How a property's value becomes its attribute's text: flags, JSON values, and text (the rest). */
const FLAGS = ["cubic", "septic", "readonly"];
const JSON_VALUES = ["knots", "state"];

/** A list as attribute text: items joined by spaces, a pair [x, y] as "x,y"; undefined when an item is neither. */
function words(list: readonly unknown[]): string | undefined {
  const out: string[] = [];
  for (const item of list) {
    if (typeof item === "number" || typeof item === "string") out.push(String(item));
    else if (Array.isArray(item) && item.every((x) => typeof x === "number")) out.push(item.join(","));
    else return undefined;
  }
  return out.join(" ");
}

/**
 * Attribute `name`'s text for a property value: null removes it; undefined: the value can't be
 * one (a function, a symbol, a circular object, a list of objects for a text attribute).
 */
function attributeText(name: string, value: unknown): string | null | undefined {
  if (value == null) return null;
  if (typeof value === "string") return value;
  if (FLAGS.includes(name)) return value ? "" : null;
  if (typeof value === "number") return String(value);
  if (typeof value !== "object") return undefined;
  if (!JSON_VALUES.includes(name)) return Array.isArray(value) ? words(value) : undefined;
  try {
    return JSON.stringify(value);
  } catch {
    return undefined; // circular or holding a BigInt
  }
}

function setProperty(el: Element, name: string, value: unknown): void {
  const text = attributeText(name, value);
  const report = reporters.get(el);
  if (text === undefined) {
    const json = JSON_VALUES.includes(name);
    const got = typeof value !== "object" ? `a ${typeof value}` : json ? "an object JSON can't write (circular, or a BigInt)" : "a list of other things";
    return report?.(name, `Property ${name}: expected ${json ? "JSON text or an object" : "text or a list"}, got ${got}; ignored, nothing changed.`);
  }
  report?.(name, null);
  if (text === null) el.removeAttribute(name);
  else if (el.getAttribute(name) !== text) el.setAttribute(name, text);
}

function getProperty(el: Element, name: string): string | boolean | null {
  const text = el.getAttribute(name);
  return FLAGS.includes(name) ? text !== null && text.trim() !== "false" : text;
}

/**
 * Every attribute as a property of the same name, as platform elements have them, so React 19,
 * Vue 3, Svelte, Angular and Lit can set either: reading gives the attribute (its text; `cubic`,
 * `septic` and `readonly` true or false); writing sets it (null or undefined removes it; the value the
 * attribute already has changes nothing, so a framework re-rendering the same value keeps the
 * reader's edits). Lists and pairs are written as words (`handles = [[0, 0], …]`,
 * `view = [-1, 6, -2, 3]`), `knots` and `state` objects as JSON. A bad value behaves as the same
 * bad attribute: a message in the applet, the applet unchanged. The accessors are defined on the
 * prototype from OBSERVED_ATTRIBUTES below, so there is one for every attribute.
 */
export interface AppletProperties {
  get handles(): string | null;
  set handles(value: string | readonly Vec2[] | null | undefined);
  get knots(): string | null;
  set knots(value: string | readonly Knot[] | null | undefined);
  get mode(): string | null;
  set mode(value: Mode | null | undefined);
  get basis(): string | null;
  set basis(value: string | readonly number[] | null | undefined);
  get cubic(): boolean;
  set cubic(value: boolean | string | null | undefined);
  get septic(): boolean;
  set septic(value: boolean | string | null | undefined);
  get readonly(): boolean;
  set readonly(value: boolean | string | null | undefined);
  get locked(): string | null;
  set locked(value: string | readonly string[] | null | undefined);
  get controls(): string | null;
  set controls(value: ControlsMode | null | undefined);
  get view(): string | null;
  set view(value: string | readonly number[] | null | undefined);
  get theme(): string | null;
  set theme(value: Theme | null | undefined);
  get state(): string | null;
  set state(value: string | AppState | null | undefined);
  get remember(): string | null;
  set remember(value: "on" | "off" | null | undefined);
}
// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging -- the interface types the accessors defined below
export class AppletProperties extends ElementBase {}

for (const name of OBSERVED_ATTRIBUTES) {
  Object.defineProperty(AppletProperties.prototype, name, {
    get(this: Element) {
      return getProperty(this, name);
    },
    set(this: Element, value: unknown) {
      setProperty(this, name, value);
    },
    configurable: true,
    enumerable: true,
  });
}

/**
 * Properties a page set on the element before it was defined (a framework that rendered before
 * the script loaded) are own properties hiding the accessors: each is taken off and set again
 * through its setter.
 */
export function upgradeProperties(el: HTMLElement, names: readonly string[]): void {
  const props = el as unknown as Record<string, unknown>;
  for (const name of names) {
    if (!Object.hasOwn(el, name)) continue;
    const value = props[name];
    delete props[name];
    props[name] = value;
  }
}
