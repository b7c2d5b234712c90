import type { Vec2 } from "../core/index";
import type { HandleId } from "../model/state";
import { arrowGeometry, drawArrows, type ArrowGeometry } from "./arrow";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { roleColor, type Palette, type Role } from "./palette";
import { clampPx, isFinitePoint, SHAPE_MARGIN } from "./safe";

/** One handle to draw, in screen space (CSS px), with its interaction state. */
export interface HandleSprite {
  id: HandleId;
  kind: Role;
  screen: Vec2;
  /** Arrow origin (the knot's position handle) for v and a handles. */
  from?: Vec2;
  label: string;
  hovered?: boolean;
  focused?: boolean;
  /** Being dragged. */
  active?: boolean;
  locked?: boolean;
  /** A zero vector drawn off its anchor (see zero-vector.ts): a dashed stub instead of an arrow. */
  zero?: boolean;
}

/** Base handle size (radius of the position circle) in px; hovered/active handles grow 25 %. */
export const HANDLE_RADIUS = 7;

/** Adds a handle's shape as a closed subpath of the current path (so many can share one fill): circle (p), square (v), upward triangle (a), size r. */
function addHandleShape(ctx: Ctx2D, kind: Role, x: number, y: number, r: number): void {
  if (kind === "p") {
    ctx.moveTo(x + r, y);
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  } else if (kind === "v") {
    const s = r * 0.9;
    ctx.rect(x - s, y - s, 2 * s, 2 * s);
  } else {
    const s = r * 1.25;
    ctx.moveTo(x, y - s);
    ctx.lineTo(x + s * 0.866, y + s * 0.5);
    ctx.lineTo(x - s * 0.866, y + s * 0.5);
    ctx.closePath();
  }
}

function radiusOf(s: HandleSprite): number {
  return HANDLE_RADIUS * (s.hovered || s.active ? 1.25 : 1);
}

function drawLock(ctx: Ctx2D, x: number, y: number, palette: Palette): void {
  ctx.save();
  ctx.globalAlpha = 1;
  ctx.fillStyle = palette.textMuted;
  ctx.strokeStyle = palette.textMuted;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(x, y - 3, 2.5, Math.PI, 0);
  ctx.stroke();
  ctx.beginPath();
  ctx.rect(x - 3.5, y - 3, 7, 5.5);
  ctx.fill();
  ctx.restore();
}

/** Fills the current path (one handle's shape, or many) in `color` and outlines it in the background colour. */
function fillAndOutline(ctx: Ctx2D, color: string, palette: Palette): void {
  ctx.fillStyle = color;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.lineJoin = "round";
  ctx.strokeStyle = palette.background;
  ctx.stroke();
}

function drawOne(ctx: Ctx2D, s: HandleSprite, palette: Palette): void {
  const x = clampPx(s.screen[0], SHAPE_MARGIN);
  const y = clampPx(s.screen[1], SHAPE_MARGIN);
  const r = radiusOf(s);
  const color = roleColor(palette, s.kind);
  ctx.save();
  if (s.hovered || s.active) {
    ctx.globalAlpha = s.active ? 0.3 : 0.2;
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.arc(x, y, r + 7, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.globalAlpha = s.locked ? 0.45 : 1;
  ctx.beginPath();
  addHandleShape(ctx, s.kind, x, y, r);
  fillAndOutline(ctx, color, palette);
  ctx.restore();
  if (s.focused) {
    // Two rings: background gap then the focus colour, visible over any fill (WCAG 2.4.11).
    ctx.save();
    ctx.lineWidth = 4.5;
    ctx.strokeStyle = palette.background;
    ctx.beginPath();
    ctx.arc(x, y, r + 5, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.lineWidth = 2.5;
    ctx.strokeStyle = palette.focus;
    ctx.stroke();
    ctx.restore();
  }
  if (s.locked) drawLock(ctx, x + r + 2, y + r + 2, palette);
}

/** Where a sprite's label goes: past the arrow tip for vectors, else up-right of the handle. */
export function labelPlacement(s: HandleSprite): { x: number; y: number; align: CanvasTextAlign; baseline: CanvasTextBaseline } {
  const r = radiusOf(s) + 6;
  const [x, y] = s.screen;
  if (s.from && isFinitePoint(s.from[0], s.from[1])) {
    const dx = x - s.from[0];
    const dy = y - s.from[1];
    const len = Math.hypot(dx, dy);
    if (len > 1 && Number.isFinite(len)) {
      const ux = dx / len;
      const uy = dy / len;
      return {
        x: x + ux * (r + 2),
        y: y + uy * (r + 2),
        align: ux > 0.38 ? "left" : ux < -0.38 ? "right" : "center",
        baseline: uy > 0.38 ? "top" : uy < -0.38 ? "bottom" : "middle",
      };
    }
  }
  return { x: x + r * 0.8, y: y - r * 0.8, align: "left", baseline: "bottom" };
}

/**
 * Draws handles: first all vector arrows (from → screen, role colour, head stopping at the
 * handle), then the shapes (circle p, square v, triangle a; role fill, background outline;
 * hovered/active grow with a halo, locked are dimmed with a lock mark, focused get a focus ring),
 * then all labels on top. Plain shapes are batched per kind (positions above vectors); hovered,
 * focused, active and locked sprites are drawn one by one after them (active last), so they stay
 * visible when handles coincide. Sprites with non-finite positions are skipped.
 */
export function drawHandles(ctx: Ctx2D, sprites: readonly HandleSprite[], palette: Palette): void {
  // Draw order: plain, then focused, then active (a stable three-way partition, O(n)).
  const buckets: HandleSprite[][] = [[], [], []];
  for (const s of sprites) {
    if (isFinitePoint(s.screen[0], s.screen[1])) buckets[s.active ? 2 : s.focused ? 1 : 0].push(s);
  }
  const ordered = buckets[0].concat(buckets[1], buckets[2]);
  // Long chains have hundreds of handles: arrows go in one stroke and one fill per role and
  // dimming, plain shapes in one fill and one outline per kind (vectors, then positions on top);
  // hovered, focused, dragged and locked handles are drawn one by one above them.
  for (const kind of ["v", "a"] as const) {
    for (const locked of [false, true]) {
      const arrows: ArrowGeometry[] = [];
      for (const s of ordered) {
        if (s.kind !== kind || !s.from || !!s.locked !== locked || s.zero) continue;
        const g = arrowGeometry(s.from, s.screen, 9, radiusOf(s) + 1);
        if (g) arrows.push(g);
      }
      if (arrows.length === 0) continue;
      ctx.save();
      ctx.globalAlpha = locked ? 0.45 : 1;
      drawArrows(ctx, arrows, roleColor(palette, kind), 2);
      ctx.restore();
    }
  }
  drawZeroStubs(ctx, ordered, palette);
  const special = (s: HandleSprite): boolean => !!(s.hovered || s.active || s.focused || s.locked);
  for (const kind of ["v", "a", "p"] as const) {
    const plain = ordered.filter((s) => s.kind === kind && !special(s));
    if (plain.length === 0) continue;
    ctx.save();
    ctx.globalAlpha = 1;
    ctx.beginPath();
    for (const s of plain) addHandleShape(ctx, kind, clampPx(s.screen[0], SHAPE_MARGIN), clampPx(s.screen[1], SHAPE_MARGIN), HANDLE_RADIUS);
    fillAndOutline(ctx, roleColor(palette, kind), palette);
    ctx.restore();
  }
  for (const s of ordered) if (special(s)) drawOne(ctx, s, palette);
  const font = uiFont(12.5, "600");
  const placed: { x: number; y: number }[] = [];
  for (const s of ordered) {
    if (!s.label) continue;
    const l = labelPlacement(s);
    // Coincident handles (e.g. a = 0 puts q5 on q3): stack their labels instead of overprinting.
    for (let k = 0; k < 8 && placed.some((q) => Math.abs(q.x - l.x) < 14 && Math.abs(q.y - l.y) < 12); k++) l.y += 14;
    placed.push({ x: l.x, y: l.y });
    drawLabel(ctx, s.label, l.x, l.y, {
      color: palette.text,
      halo: palette.background,
      font,
      align: l.align,
      baseline: l.baseline,
    });
  }
}

/** Zero vectors' handles sit off their anchors: a short dashed line ties each to its anchor. */
function drawZeroStubs(ctx: Ctx2D, sprites: readonly HandleSprite[], palette: Palette): void {
  for (const s of sprites) {
    if (!s.zero || !s.from) continue;
    ctx.save();
    ctx.globalAlpha = s.locked ? 0.45 : 1;
    ctx.strokeStyle = roleColor(palette, s.kind);
    ctx.lineWidth = 1.5;
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(s.from[0], s.from[1]);
    ctx.lineTo(s.screen[0], s.screen[1]);
    ctx.stroke();
    ctx.restore();
  }
}
