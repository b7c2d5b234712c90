#!/usr/bin/env node
/**
 * The Custom Elements Manifest (custom-elements.json, schema 2.1.0) of <quintic-hermite-applet>,
 * generated from the shipped typings src/element/quintic-hermite-applet.d.ts: the attributes and
 * their properties (interface QuinticHermiteAppletProperties), the methods (class
 * QuinticHermiteApplet), the events (QuinticHermiteAppletEventMap) and the CSS custom properties
 * (@cssprop in the class's doc comment), each with its doc line. The typings themselves are
 * checked against the real class by `npm run typecheck` (tests/e2e/fixtures/declaration-check.ts)
 * and the manifest against the running element by tests/unit/element/manifest.test.ts.
 * Usage: node scripts/custom-elements-manifest.mjs          writes custom-elements.json
 *        node scripts/custom-elements-manifest.mjs --check  exits 1 when the file is stale (the build runs this)
 */
import { readFileSync, writeFileSync } from "node:fs";
import { resolve } from "node:path";

const root = resolve(import.meta.dirname, "..");
const TYPINGS = "src/element/quintic-hermite-applet.d.ts";
export const MANIFEST = resolve(root, "custom-elements.json");
const MODULE = "dist/quintic-hermite-applet.js";

/** The body of the block that starts with `head` (up to its closing brace at the start of a line). */
function block(text, head) {
  const start = text.indexOf(head);
  if (start < 0) throw new Error(`${TYPINGS}: no "${head}"`);
  const open = text.indexOf("{\n", start) + 2;
  return { body: text.slice(open, text.indexOf("\n}", open)), start };
}

/** A doc comment's text: one line, without the stars and without @tags. */
function docText(comment) {
  return comment
    .trim()
    .replace(/^\/\*\*|\*\/$/g, "")
    .split("\n")
    .map((l) => l.replace(/^\s*\* ?/, "").trim())
    .filter((l) => l !== "" && !l.startsWith("@"))
    .join(" ");
}

/** Each `/** doc *\/` followed by a member line in `body`: [doc, line]. */
function documented(body) {
  return [...body.matchAll(/\/\*\*([\s\S]*?)\*\/\s*\n\s*([^\n]+)/g)].map((m) => [docText(m[1]), m[2].trim()]);
}

/** Splits at the commas outside brackets and quotes. */
function topLevel(list) {
  const out = [];
  let depth = 0;
  let quote = null;
  let cur = "";
  for (const ch of list) {
    if (quote) quote = ch === quote ? null : quote;
    else if (ch === '"' || ch === "'") quote = ch;
    else if ("{[(<".includes(ch)) depth++;
    else if ("}])>".includes(ch)) depth--;
    if (ch === "," && depth === 0 && !quote) {
      out.push(cur.trim());
      cur = "";
    } else cur += ch;
  }
  if (cur.trim() !== "") out.push(cur.trim());
  return out;
}

/** The manifest as an object, from the typings' text. */
export function manifest(typings = readFileSync(resolve(root, TYPINGS), "utf8")) {
  const props = documented(block(typings, "export interface QuinticHermiteAppletProperties").body).map(([description, line]) => {
    const m = /^(\w+)\?: (.+);$/.exec(line);
    if (!m) throw new Error(`${TYPINGS}: can't read the property line "${line}"`);
    const type = m[2].replace(/ \| null$/, "");
    return { name: m[1], type, description };
  });
  const cls = block(typings, "declare class QuinticHermiteApplet");
  const classDoc = typings.slice(typings.lastIndexOf("/**", cls.start), cls.start);
  const methods = documented(cls.body).flatMap(([description, line]) => {
    const m = /^(\w+)\((.*)\): (.+);$/.exec(line);
    if (!m) return [];
    const parameters = topLevel(m[2]).map((p) => {
      const [, name, optional, type] = /^(\w+)(\??): (.+)$/.exec(p);
      return { name, ...(optional ? { optional: true } : {}), type: { text: type } };
    });
    return [{ kind: "method", name: m[1], description, ...(parameters.length ? { parameters } : {}), return: { type: { text: m[3] } } }];
  });
  const events = documented(block(typings, "export interface QuinticHermiteAppletEventMap").body).map(([description, line]) => {
    const [, name, type] = /^(\w+): (.+);$/.exec(line);
    return { name, type: { text: type }, description };
  });
  const cssProperties = [...classDoc.matchAll(/@cssprop (--[\w-]+) - ([^\n]+?)(?: Default: ([^\n]+?)\.)?\n/g)].map((m) => ({
    name: m[1],
    description: m[2],
    ...(m[3] ? { default: m[3] } : {}),
  }));
  const flag = (p) => p.type === "boolean";
  return {
    schemaVersion: "2.1.0",
    readme: "README.md",
    modules: [
      {
        kind: "javascript-module",
        path: MODULE,
        declarations: [
          {
            kind: "class",
            name: "QuinticHermiteApplet",
            tagName: "quintic-hermite-applet",
            customElement: true,
            description: docText(classDoc),
            superclass: { name: "HTMLElement", package: "global:" },
            attributes: props.map((p) => ({ name: p.name, fieldName: p.name, type: { text: flag(p) ? "boolean" : "string" }, description: p.description })),
            members: [
              ...props.map((p) => ({
                kind: "field",
                name: p.name,
                type: { text: flag(p) ? "boolean" : `${p.type} | null` },
                description: p.description,
                attribute: p.name,
                reflects: true,
              })),
              ...methods,
            ],
            events,
            cssProperties,
          },
        ],
        exports: [{ kind: "custom-element-definition", name: "quintic-hermite-applet", declaration: { name: "QuinticHermiteApplet", module: MODULE } }],
      },
    ],
  };
}

/** The manifest file's text (two-space JSON and a final newline). */
export function manifestText(typings) {
  return `${JSON.stringify(manifest(typings), null, 2)}\n`;
}

const isMain = process.argv[1] && resolve(process.argv[1]) === resolve(import.meta.filename);
if (isMain) {
  const text = manifestText();
  if (process.argv.includes("--check")) {
    let current = "";
    try {
      current = readFileSync(MANIFEST, "utf8");
    } catch {
      // missing: stale
    }
    if (current !== text) {
      console.error(`custom-elements.json is out of date with ${TYPINGS}: run npm run manifest and commit it`);
      process.exit(1);
    }
    console.log("custom-elements.json matches the typings");
  } else {
    writeFileSync(MANIFEST, text);
    console.log(`wrote custom-elements.json from ${TYPINGS}`);
  }
}
