// The checks, run in every engine through the same driver interface (driver.mjs). Each gets a
// Session `t` (harness.mjs); each fails if any page it opened recorded a script error.
import assert from "node:assert/strict";
import { isDeepStrictEqual } from "node:util";

/** Quintic Hermite basis in the notes' order p0, v0, a0, a1, v1, p1. */
function basis(t) {
  const t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  return [1 - 10 * t3 + 15 * t4 - 6 * t5, t - 6 * t3 + 8 * t4 - 3 * t5, 0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5, 0.5 * t3 - t4 + 0.5 * t5, -4 * t3 + 7 * t4 - 3 * t5, 10 * t3 - 15 * t4 + 6 * t5];
}

/** c(t) of a segment from its two knots (t in [0, 1]). */
function curvePoint([k0, k1], t) {
  const h = basis(t);
  const terms = [k0.p, k0.v, k0.a, k1.a, k1.v, k1.p];
  return [0, 1].map((i) => terms.reduce((sum, q, j) => sum + h[j] * q[i], 0));
}

const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const fmt = (q) => `x ${q[0].toFixed(2)}, y ${q[1].toFixed(2)}`;
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

/** Drags handle `name` by (dx, dy) px; returns the states and positions before and after. */
async function dragHandle(t, name, dx, dy) {
  const before = await t.page((qh) => qh.state());
  const center = await t.page((qh, n) => qh.point(qh.handle(n)), name);
  await t.page((qh) => qh.countEvents());
  const from = { x: Math.round(center.x), y: Math.round(center.y) };
  const to = { x: from.x + dx, y: from.y + dy };
  await t.mouseDrag(from, to);
  const after = await t.page((qh) => qh.state());
  const end = await t.page((qh, n) => qh.point(qh.handle(n)), name);
  const events = await t.page(() => window.__qhEvents);
  return { before, after, center, end, to, events };
}

/** The segment mode's six handles: which knot field each one's drag must change. */
const SEGMENT_HANDLES = { q0: [0, "p"], q1: [0, "v"], q2: [0, "a"], q3: [1, "p"], q4: [1, "v"], q5: [1, "a"] };

/** Asserts that dragging `name` by (dx, dy) changed exactly its vector, by the pointer's delta. */
async function expectExactDrag(t, name, dx, dy) {
  const { before, after, center, end, events } = await dragHandle(t, name, dx, dy);
  const [knot, field] = SEGMENT_HANDLES[name];
  assert.deepEqual(after.view, before.view, "the view stays put during a drag");
  const { scale } = await t.page((qh, view) => qh.toPage([0, 0], view), before.view);
  // Exactly its vector changed: every other number of the state is as before.
  const expected = structuredClone(before);
  expected.knots[knot][field] = after.knots[knot][field];
  assert.deepEqual(after, expected, `dragging ${name} changes knots[${knot}].${field} only`);
  // …by the pointer's delta in world units (y up), within a pixel.
  const moved = [after.knots[knot][field][0] - before.knots[knot][field][0], after.knots[knot][field][1] - before.knots[knot][field][1]];
  const tol = 1 / scale;
  assert.ok(Math.abs(moved[0] - dx / scale) <= tol && Math.abs(moved[1] + dy / scale) <= tol, `${name} moved by (${moved}) world, expected (${dx / scale}, ${-dy / scale}) ± ${tol}`);
  // The handle ends under the pointer: its button, and the world point drawn there.
  const target = { x: center.x + dx, y: center.y + dy };
  assert.ok(dist(end, target) <= 1, `${name}'s button centre ${JSON.stringify(end)} is within 1 px of ${JSON.stringify(target)}`);
  const q = field === "p" ? after.knots[knot].p : add(after.knots[knot].p, after.knots[knot][field]);
  const drawn = await t.page((qh, p) => qh.toPage(p), q);
  assert.ok(dist(drawn, target) <= 1.5, `${name} (world ${q}) is drawn at ${JSON.stringify(drawn)}, within 1.5 px of ${JSON.stringify(target)}`);
  assert.ok(events.input >= 1 && events.change === 1, `input events while moving, one change at the end (got ${JSON.stringify(events)})`);
  return after;
}

export const checks = [
  {
    name: "the element upgrades and answers getState",
    async run(t) {
      await t.open("/");
      const s = await t.page((qh) => qh.el().getState());
      assert.equal(s.version, 1);
      assert.equal(s.mode, "segment");
      assert.deepEqual(s.knots.map((k) => k.t), [0, 1]);
      // getState is a deep copy: changing it changes nothing.
      const again = await t.page((qh) => {
        const a = qh.el().getState();
        a.knots[0].p[0] = 99;
        return qh.el().getState();
      });
      assert.deepEqual(again, s);
      // The six handle buttons, named from the state.
      const names = await t.page((qh) => [...qh.root().querySelectorAll("button")].map((b) => b.getAttribute("aria-label") ?? "").filter((n) => /^q\d:/.test(n)));
      const [k0, k1] = s.knots;
      const qs = [k0.p, add(k0.p, k0.v), add(k0.p, k0.a), k1.p, add(k1.p, k1.v), add(k1.p, k1.a)];
      const roles = ["position p0", "velocity at p0", "acceleration at p0", "position p1", "velocity at p1", "acceleration at p1"];
      assert.deepEqual(names, qs.map((q, i) => `q${i}: ${roles[i]}, ${fmt(q)}`));
      await t.noErrors();
    },
  },
  {
    name: "the canvas is drawn, and redrawn from a new state",
    async run(t) {
      await t.open("/");
      const ink = await t.page((qh) => (qh.el().flush(), qh.ink()));
      assert.ok(ink > 0.005, `canvas has drawn pixels (ink ${ink})`);
      const s = await t.page((qh) => qh.el().getState());
      // The curve is dark (light theme) where c(t) says it is; t = 0.5 carries the cursor mark.
      for (const tt of [0.2, 0.35, 0.65, 0.8]) {
        const at = await t.page((qh, p) => qh.toPage(p), curvePoint(s.knots, tt));
        assert.ok((await t.page((qh, p) => qh.darkest(p), at)) < 400, `curve drawn at c(${tt})`);
      }
      const next = structuredClone(s);
      next.knots[1].p = [4, 2];
      next.knots[0].v = [3, -2];
      await t.page((qh, st) => qh.el().setState(st), next);
      for (const tt of [0.2, 0.35, 0.65, 0.8]) {
        const at = await t.page((qh, p) => (qh.el().flush(), qh.toPage(p)), curvePoint(next.knots, tt));
        assert.ok((await t.page((qh, p) => qh.darkest(p), at)) < 400, `new curve drawn at c(${tt})`);
      }
      await t.screenshot("start");
      await t.noErrors();
    },
  },
  {
    name: "a mouse drag moves exactly the handle's vector, and the handle ends under the pointer",
    async run(t) {
      await t.open("/");
      await expectExactDrag(t, "q1", -37, 23);
      await expectExactDrag(t, "q5", 29, 31);
      await expectExactDrag(t, "q3", -24, -41);
      await t.screenshot("dragged");
      await t.noErrors();
    },
  },
  {
    name: "arrow keys step the focused handle, its name follows; Ctrl+Z, Ctrl+Shift+Z",
    async run(t) {
      await t.open("/");
      const before = await t.page((qh) => qh.state());
      await t.page((qh) => qh.handle("q1").focus());
      await t.press("ArrowRight");
      const one = await t.page((qh) => qh.state());
      const step = one.knots[0].v[0] - before.knots[0].v[0];
      assert.ok(step > 0, `ArrowRight moved v0.x (step ${step})`);
      assert.equal(one.knots[0].v[1], before.knots[0].v[1]);
      await t.press("Shift+ArrowUp");
      const two = await t.page((qh) => qh.state());
      assert.ok(Math.abs(two.knots[0].v[1] - one.knots[0].v[1] - 10 * step) < 1e-9, "Shift+ArrowUp steps ten times as far");
      assert.equal(two.knots[0].v[0], one.knots[0].v[0]);
      assert.deepEqual(two.knots[1], before.knots[1]);
      const name = await t.page((qh) => qh.handle("q1").getAttribute("aria-label"));
      assert.equal(name, `q1: velocity at p0, ${fmt(add(two.knots[0].p, two.knots[0].v))}`);
      const focused = await t.page((qh) => qh.root().activeElement === qh.handle("q1"));
      assert.ok(focused, "q1 keeps the focus");
      // Undo and redo from the keyboard.
      await t.press("Control+z");
      assert.deepEqual((await t.page((qh) => qh.state())).knots, one.knots, "Ctrl+Z undoes the last step");
      await t.press("Control+Shift+z");
      assert.deepEqual((await t.page((qh) => qh.state())).knots, two.knots, "Ctrl+Shift+Z redoes it");
      await t.noErrors();
    },
  },
  {
    name: "the toggles: H0…H5, Basis functions, Cubic basis, the t slider",
    async run(t) {
      await t.open("/");
      const before = await t.page((qh) => qh.state());
      for (let i = 0; i < 6; i++) {
        const box = await t.page((qh, n) => qh.point(qh.checkbox(n)), `H${i}`);
        await t.click(box);
        const s = await t.page((qh) => qh.state());
        assert.equal(s.basis.quintic[i], false, `H${i} unticked`);
        assert.equal(await t.page((qh, n) => qh.checkbox(n).checked, `H${i}`), false);
        assert.deepEqual(s.knots, before.knots);
      }
      const panel = await t.page((qh) => qh.point(qh.checkbox("Basis functions")));
      await t.click(panel);
      assert.equal((await t.page((qh) => qh.state())).basis.visible, false);
      // What is shown follows in the next frame.
      await t.waitFor("H0 hidden with the panel", (qh) => !qh.shown(qh.checkbox("H0")));
      await t.click(await t.page((qh) => qh.point(qh.checkbox("Basis functions"))));
      assert.equal((await t.page((qh) => qh.state())).basis.visible, true);
      await t.waitFor("H0 shown again", (qh) => qh.shown(qh.checkbox("H0")));
      const plain = await t.page((qh) => qh.digest());
      await t.click(await t.page((qh) => qh.point(qh.checkbox("Cubic basis"))));
      const s = await t.page((qh) => qh.state());
      assert.equal(s.basis.cubic, true);
      assert.deepEqual(s.knots, before.knots);
      assert.notEqual(await t.page((qh) => qh.digest()), plain, "the cubic curve is drawn on the canvas");
      // The t slider, by keyboard.
      await t.page((qh) => qh.root().querySelector("input[type=range][aria-label=t]").focus());
      const label = await t.page((qh) => qh.root().activeElement.getAttribute("aria-label") ?? qh.root().activeElement.labels?.[0]?.textContent.trim());
      assert.equal(label, "t");
      await t.press("ArrowRight");
      const t1 = (await t.page((qh) => qh.state())).t;
      assert.ok(t1 > before.t, `t went up from ${before.t} (now ${t1})`);
      await t.screenshot("toggles");
      await t.noErrors();
    },
  },
  {
    name: "switching to piecewise: a C² chain, segments added, a knot dragged, and back",
    async run(t) {
      await t.open("/");
      const segment = await t.page((qh) => qh.state());
      await t.click(await t.page((qh) => qh.point(qh.checkbox("Piecewise"))));
      const chain1 = await t.page((qh) => qh.state());
      assert.equal(chain1.mode, "piecewise");
      assert.deepEqual(chain1.knots, segment.knots);
      await t.waitFor("Add segment shown", (qh) => qh.shown(qh.button("Add segment")));
      for (let i = 0; i < 2; i++) await t.click(await t.page((qh) => qh.point(qh.button("Add segment"))));
      const chain = await t.page((qh) => qh.state());
      assert.deepEqual(chain.knots.map((k) => k.t), [0, 1, 2, 3]);
      const ink = await t.page((qh) => qh.ink());
      assert.ok(ink > 0.005, `chain drawn (ink ${ink})`);
      // Drag knot 1's position: only it moves (v and a of every knot, and the other knots, stay).
      const { before, after, center, end } = await dragHandle(t, "knot 1 position", 30, -20);
      assert.deepEqual(after.knots.filter((_, i) => i !== 1), before.knots.filter((_, i) => i !== 1));
      assert.deepEqual([after.knots[1].v, after.knots[1].a], [before.knots[1].v, before.knots[1].a]);
      assert.ok(dist(end, { x: center.x + 30, y: center.y - 20 }) <= 1, `knot 1 ends under the pointer (${JSON.stringify(end)})`);
      await t.screenshot("piecewise");
      await t.click(await t.page((qh) => qh.point(qh.checkbox("Piecewise"))));
      const back = await t.page((qh) => qh.state());
      assert.equal(back.mode, "segment");
      assert.deepEqual(back.knots, after.knots.slice(0, 2));
      await t.waitFor("q5 back", (qh) => qh.shown(qh.handle("q5")));
      await t.noErrors();
    },
  },
  {
    name: "the URL keeps the work over a reload",
    async run(t) {
      await t.open("/");
      assert.equal(await t.page(() => location.hash), "");
      const { after } = await dragHandle(t, "q0", 30, 30);
      await t.waitFor("the URL hash to be written", () => location.hash.length > 1);
      const url = await t.page(() => location.href);
      await t.reload();
      assert.equal(await t.page(() => location.href), url);
      const again = await t.page((qh) => qh.state());
      assert.deepEqual(again.knots, after.knots);
      const name = await t.page((qh) => qh.handle("q0").getAttribute("aria-label"));
      assert.equal(name, `q0: position p0, ${fmt(after.knots[0].p)}`);
      await t.noErrors();
    },
  },
  {
    name: "a reload right after a keyboard or mouse edit keeps it, in the same document",
    async run(t) {
      await t.open("/");
      const docs = () => t.page(() => JSON.parse(localStorage.getItem("quintic-hermite-applet:docs") ?? "[]").length);
      await t.page((qh) => qh.handle("q1").focus());
      await t.press("ArrowRight");
      await t.press("ArrowUp");
      const keyed = await t.page((qh) => qh.state());
      await t.reload(); // at once: the page writes as it goes
      assert.deepEqual((await t.page((qh) => qh.state())).knots, keyed.knots, "the keyboard edit survives");
      const { after } = await dragHandle(t, "q4", 22, 14);
      await t.reload();
      assert.deepEqual((await t.page((qh) => qh.state())).knots, after.knots, "the drag survives");
      assert.equal(await docs(), 1, "one document in Recent work, whatever the reloads");
      await t.noErrors();
    },
  },
  {
    name: "a course page's applet keeps the reader's work over a reload; Reset to the original brings the page's back",
    async run(t) {
      await t.open("/__engines/memory.html");
      const original = await t.page((qh) => qh.state());
      const { after } = await dragHandle(t, "q1", 25, -20);
      assert.notDeepEqual(after.knots, original.knots);
      await t.reload();
      assert.deepEqual((await t.page((qh) => qh.state())).knots, after.knots, "kept over the reload");
      await t.click(await t.page((qh) => qh.point(qh.button("Reset to the original"))));
      assert.deepEqual((await t.page((qh) => qh.state())).knots, original.knots, "Reset: the page's curve");
      await t.reload();
      assert.deepEqual((await t.page((qh) => qh.state())).knots, original.knots, "and so after a reload");
      await t.screenshot("memory-reset");
      await t.noErrors();
    },
  },
  {
    name: "two tabs of one course page: the stale tab's edit is held, not written over the newer work",
    async run(t) {
      const note = () => t.page((qh) => qh.root().querySelector(".memory-note")?.textContent ?? "");
      const saved = () => t.page(() => {
        const raw = Object.entries(localStorage).find(([k]) => k.startsWith("quintic-hermite-applet:applet:"))?.[1];
        return raw ? JSON.parse(decodeURIComponent(JSON.parse(raw).body)).knots : null;
      });
      await t.open("/__engines/memory.html");
      await t.newTab("/__engines/memory.html");
      await t.useTab(0);
      await t.page((qh) => qh.handle("q1").focus());
      for (let i = 0; i < 3; i++) await t.press("ArrowRight");
      const newer = await t.page((qh) => qh.state());
      // Each press is written when the page is next idle: wait for the copy of the third.
      for (const end = Date.now() + 30_000; ; await new Promise((r) => setTimeout(r, 100))) {
        const knots = await saved();
        if (isDeepStrictEqual(knots, newer.knots)) break;
        if (Date.now() > end) assert.deepEqual(knots, newer.knots, "tab 1's copy of its third edit is written");
      }
      await t.useTab(1);
      await t.waitFor("tab 2 to hear of it", (qh) => (qh.root().querySelector(".memory-note")?.textContent ?? "").startsWith("This applet was changed in another tab."));
      await t.page((qh) => qh.handle("q4").focus());
      await t.press("ArrowLeft");
      await t.waitFor("tab 2 to hold its edit", (qh) => (qh.root().querySelector(".memory-note")?.textContent ?? "").includes("your latest change here is not saved"));
      assert.match(await note(), /Show the newer work.*Keep mine/);
      assert.deepEqual(await saved(), newer.knots, "the newer work is what is kept");
      await t.useTab(0);
      await t.reload({ focus: false });
      assert.deepEqual((await t.page((qh) => qh.state())).knots, newer.knots, "tab 1 reloads to its work");
      await t.closeOtherTabs();
      await t.noErrors();
    },
  },
  {
    name: "two tabs of an ?embed frame's page: the stale tab's edit is held, the newer work survives a reload",
    async run(t) {
      const notice = () => t.page(() => document.getElementById("page-notice")?.textContent ?? "");
      await t.open("/?embed");
      await t.newTab("/?embed");
      await t.useTab(0);
      await t.page((qh) => qh.handle("q1").focus());
      for (let i = 0; i < 10; i++) await t.press("ArrowRight");
      const newer = await t.page((qh) => qh.state());
      await t.reload({ focus: false }); // written as the page goes
      assert.deepEqual((await t.page((qh) => qh.state())).knots, newer.knots, "tab 1's ten edits after its reload");
      await t.useTab(1);
      await t.waitFor("tab 2 to hear of it", () => (document.getElementById("page-notice")?.textContent ?? "").startsWith("This work was changed in another tab."));
      await t.page((qh) => qh.handle("q4").focus());
      await t.press("ArrowLeft");
      await t.waitFor("tab 2 to hold its edit", () => (document.getElementById("page-notice")?.textContent ?? "").includes("your latest change here is not saved"));
      assert.match(await notice(), /Show the newer work.*Keep mine/);
      await t.useTab(0);
      await t.reload({ focus: false });
      assert.deepEqual((await t.page((qh) => qh.state())).knots, newer.knots, "the newer work survives the reload");
      await t.closeOtherTabs();
      await t.noErrors();
    },
  },
  {
    name: "the embed module works on a host page under a strict CSP",
    async run(t) {
      await t.open("/__engines/csp-host.html");
      const info = await t.page((qh) => ({ module: [...document.scripts].map((s) => s.type + " " + new URL(s.src).pathname), ink: (qh.el().flush(), qh.ink()), toolbar: getComputedStyle(qh.root().querySelector("[role=toolbar]")).display }));
      assert.deepEqual(info.module, [" /__errors.js", "module /quintic-hermite-applet.js"]);
      assert.ok(info.ink > 0.005, `drawn (ink ${info.ink})`);
      assert.equal(info.toolbar, "flex", "the element's own stylesheet applies");
      const { before, after } = await dragHandle(t, "q1", 20, 20);
      assert.notDeepEqual(after.knots[0].v, before.knots[0].v, "a drag works");
      await t.screenshot("csp-host");
      await t.noErrors(); // includes CSP violations: none so far
      // The policy is in force in this engine: an inline script is blocked and reported.
      const probe = await t.page(
        () =>
          new Promise((resolve) => {
            document.addEventListener("securitypolicyviolation", (e) => resolve({ ran: !!window.__inlineRan, directive: e.violatedDirective }), { once: true });
            const s = document.createElement("script");
            s.textContent = "window.__inlineRan = true";
            document.body.append(s);
            setTimeout(() => resolve({ ran: !!window.__inlineRan, directive: null }), 5000);
          }),
      );
      assert.equal(probe.ran, false, "inline script blocked");
      assert.match(String(probe.directive), /^script-src/);
      const errs = await t.page(() => window.__errors.splice(0));
      assert.equal(errs.length, 1, `one violation recorded: ${errs}`);
      await t.noErrors();
    },
  },
  {
    name: "no script errors: the recorder catches them; the demo page and Play run clean",
    async run(t) {
      await t.open("/");
      // The recorder works in this engine (so a clean run means something).
      await t.page(() => {
        setTimeout(() => {
          throw new Error("probe");
        });
        Promise.reject(new Error("probe rejection"));
      });
      const caught = await t.waitFor("the probe errors to be recorded", () => window.__errors.length >= 2 && window.__errors.splice(0));
      assert.ok(caught.some((e) => e.includes("probe rejection")) && caught.some((e) => /error: .*probe/.test(e)), `recorded: ${caught}`);
      // Play for a moment (requestAnimationFrame, the motion readouts), then stop.
      await t.click(await t.page((qh) => qh.point(qh.button("Play"))));
      const ts = [];
      for (let i = 0; i < 3; i++) {
        await new Promise((r) => setTimeout(r, 400));
        ts.push(await t.page((qh) => qh.el().getState().t));
      }
      await t.click(await t.page((qh) => qh.point(qh.root().querySelector("button.play"))));
      assert.ok(ts[0] < ts[1] && ts[1] < ts[2], `Play moves t forward (${ts})`);
      await t.open("/demo.html");
      const inks = await t.page((qh) => [...document.querySelectorAll(qh.TAG)].map((el) => (el.flush(), el.shadowRoot.querySelector("canvas.scene"))).map((c) => {
        const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 60) n++;
        return n / (d.length / 4);
      }));
      assert.ok(inks.length >= 2 && inks.every((x) => x > 0.005), `every demo applet drawn: ${inks}`);
      await t.screenshot("demo");
      await t.noErrors();
    },
  },
];
