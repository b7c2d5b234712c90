// SvgCtx (src/view/svg-ctx.ts): a Ctx2D that records SVG elements.
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test } from "vitest";
import { SvgCtx } from "../../../src/view/svg-ctx";
import { xmlProblem } from "./xml-check";

const one = (draw: (ctx: SvgCtx) => void): string[] => {
  const ctx = new SvgCtx();
  draw(ctx);
  return ctx.elements();
};

describe("SvgCtx", () => {
  test("paths: lines, rectangles and closed subpaths; fill and stroke with their styles", () => {
    const [fill, stroke] = one((c) => {
      c.beginPath();
      c.moveTo(1, 2);
      c.lineTo(3.456, 4);
      c.closePath();
      c.rect(10, 20, 5, -6);
      c.fillStyle = "#123456";
      c.fill();
      c.strokeStyle = "red";
      c.lineWidth = 2.5;
      c.lineCap = "round";
      c.lineJoin = "round";
      c.setLineDash([4, 2]);
      c.lineDashOffset = 1;
      c.globalAlpha = 0.5;
      c.stroke();
    });
    expect(fill).toBe('<path d="M1 2L3.46 4ZM10 20L15 20L15 14L10 14Z" fill="#123456"/>');
    expect(stroke).toBe(
      '<path d="M1 2L3.46 4ZM10 20L15 20L15 14L10 14Z" fill="none" stroke="red" stroke-width="2.5" stroke-linecap="round" stroke-linejoin="round" stroke-dasharray="4 2" stroke-dashoffset="1" opacity="0.5"/>',
    );
  });

  test("arcs: a full circle as two half arcs, the canvas's clockwise and anticlockwise sweeps", () => {
    const [circle, upper, lower] = one((c) => {
      c.beginPath();
      c.arc(10, 10, 5, 0, 2 * Math.PI);
      c.fill();
      c.beginPath();
      c.arc(0, 0, 2, Math.PI, 0); // clockwise from the left through the top (y down): the upper half
      c.stroke();
      c.beginPath();
      c.arc(0, 0, 2, Math.PI, 0, true); // anticlockwise: the lower half
      c.stroke();
    });
    expect(circle).toBe('<path d="M15 10A5 5 0 0 1 5 10A5 5 0 0 1 15 10" fill="#000000"/>');
    expect(upper).toMatch(/^<path d="M-2 0A2 2 0 0 1 2 0"/);
    expect(lower).toMatch(/^<path d="M-2 0A2 2 0 0 0 2 0"/);
  });

  test("an arc after moveTo to its start adds no line; one elsewhere adds the line to its start", () => {
    const [a, b] = one((c) => {
      c.beginPath();
      c.moveTo(7, 0);
      c.arc(0, 0, 7, 0, 2 * Math.PI);
      c.fill();
      c.beginPath();
      c.moveTo(0, 0);
      c.arc(0, 0, 3, 0, Math.PI / 2);
      c.stroke();
    });
    expect(a).toMatch(/^<path d="M7 0A7 7/);
    expect(b).toMatch(/^<path d="M0 0L3 0A3 3 0 0 1 0 3"/);
  });

  test("save and restore keep styles and the clip; nested clips intersect", () => {
    const els = one((c) => {
      c.fillStyle = "blue";
      c.save();
      c.fillStyle = "green";
      c.beginPath();
      c.rect(0, 0, 10, 10);
      c.clip();
      c.save();
      c.beginPath();
      c.rect(5, 5, 10, 10);
      c.clip();
      c.fillRect(0, 0, 20, 20);
      c.restore();
      c.fillRect(1, 1, 2, 2);
      c.restore();
      c.fillRect(3, 3, 4, 4);
    });
    expect(els).toEqual([
      '<clipPath id="clip1"><path d="M0 0L10 0L10 10L0 10Z"/></clipPath>',
      '<clipPath id="clip2" clip-path="url(#clip1)"><path d="M5 5L15 5L15 15L5 15Z"/></clipPath>',
      '<rect x="0" y="0" width="20" height="20" fill="green" clip-path="url(#clip2)"/>',
      '<rect x="1" y="1" width="2" height="2" fill="green" clip-path="url(#clip1)"/>',
      '<rect x="3" y="3" width="4" height="4" fill="blue"/>',
    ]);
  });

  test("text: escaped, font as attributes, canvas align and baseline mapped; the measure is approximate", () => {
    const ctx = new SvgCtx();
    ctx.font = '600 12.5px "My <Font>", serif';
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillStyle = "#111111";
    ctx.fillText(`a<b & "c"`, 3, 4);
    ctx.strokeStyle = "#ffffff";
    ctx.lineWidth = 3;
    ctx.strokeText("x", 1, 2);
    const [filled, stroked] = ctx.elements();
    expect(filled).toBe(
      '<text x="3" y="4" font-size="12.5" font-family="&quot;My &lt;Font&gt;&quot;, serif" font-weight="600" text-anchor="middle" dominant-baseline="text-before-edge" fill="#111111">a&lt;b &amp; &quot;c&quot;</text>',
    );
    expect(stroked).toContain('fill="none" stroke="#ffffff" stroke-width="3"');
    expect(ctx.measureText("abcd").width).toBeCloseTo(4 * 0.6 * 12.5, 9);
  });

  test("non-finite arguments are ignored, as a canvas ignores them; empty paths draw nothing", () => {
    const els = one((c) => {
      c.beginPath();
      c.moveTo(NaN, 0);
      c.lineTo(Infinity, 1);
      c.arc(0, 0, NaN, 0, 1);
      c.stroke();
      c.fillRect(0, 0, NaN, 1);
      c.fillText("t", NaN, 0);
      c.lineWidth = -1;
      c.globalAlpha = 2;
      c.beginPath();
      c.moveTo(0, 0);
      c.lineTo(1, 1);
      c.stroke();
    });
    expect(els).toEqual(['<path d="M0 0L1 1" fill="none" stroke="#000000" stroke-width="1" stroke-miterlimit="10"/>']);
  });

  test("any drawing gives a well-formed document with finite, bounded, exponent-free numbers", () => {
    const num = fc.oneof(fc.double(), fc.double({ min: -2000, max: 2000, noNaN: true }));
    const op = fc.oneof(
      fc.tuple(fc.constant("moveTo"), num, num),
      fc.tuple(fc.constant("lineTo"), num, num),
      fc.tuple(fc.constant("arc"), num, num, num, num, num),
      fc.tuple(fc.constant("rect"), num, num, num, num),
      fc.tuple(fc.constant("fillRect"), num, num, num, num),
      fc.tuple(fc.constant("fillText"), fc.string(), num, num),
      fc.tuple(fc.constant("lineWidth"), num),
      fc.tuple(fc.constant("globalAlpha"), num),
      fc.tuple(fc.constant("dash"), num, num, num),
      fc.constantFrom(["fill"], ["stroke"], ["clip"], ["save"], ["restore"], ["beginPath"], ["closePath"]),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 40 }), fc.string(), (ops, title) => {
        const c = new SvgCtx();
        for (const [name, ...a] of ops as [string, ...unknown[]][]) {
          const x = a as number[];
          if (name === "lineWidth") c.lineWidth = x[0];
          else if (name === "globalAlpha") c.globalAlpha = x[0];
          else if (name === "dash") c.setLineDash(x);
          else if (name === "fillText") c.fillText(String(a[0]), x[1], x[2]);
          else (c as unknown as Record<string, (...args: unknown[]) => void>)[name](...a);
        }
        const svg = c.document(100, 50, title);
        expect(xmlProblem(svg)).toBeNull();
        const outsideText = svg.replace(/>[^<]*</g, "><");
        expect(outsideText).not.toMatch(/NaN|Infinity|\de[+-]?\d/);
        for (const v of outsideText.match(/-?\d+(\.\d+)?/g) ?? []) expect(Math.abs(Number(v))).toBeLessThanOrEqual(1e7);
      }),
      runs(300),
    );
  });
});
