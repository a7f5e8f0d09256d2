/** Labels on a pane that must not run together: grid labels thinned, envelope labels moved apart. */
import type L from "leaflet";

/** Labels closer than this (screen pixels) count as touching. */
const GAP_PX = 3;
/** An envelope label is moved by its height at most this many times up or down to find room. */
const MAX_SHIFTS = 6;

type Box = { left: number; right: number; top: number; bottom: number };
const touches = (a: Box, b: Box) =>
  a.left < b.right + GAP_PX && b.left < a.right + GAP_PX && a.top < b.bottom + GAP_PX && b.top < a.bottom + GAP_PX;

/** Hide each label that touches one kept before it (in document order), so an axis reads "0 20 40", not "0204060". */
export function thin(spans: readonly HTMLElement[]): void {
  const kept: Box[] = [];
  for (const s of spans) {
    s.style.visibility = "";
    const b = s.getBoundingClientRect();
    if (b.width === 0 || kept.some((k) => touches(k, b))) s.style.visibility = "hidden";
    else kept.push(b);
  }
}

/** Move each label that touches one placed before it up or down by its height until it touches none. */
export function spread(spans: readonly HTMLElement[]): void {
  const placed: Box[] = [];
  for (const s of spans) {
    s.style.transform = "";
    const b = s.getBoundingClientRect();
    if (b.width === 0) continue;
    const h = b.height + GAP_PX;
    let dy = 0;
    for (let i = 1; i <= 2 * MAX_SHIFTS && placed.some((p) => touches(p, shifted(b, dy))); i++)
      dy = (i % 2 ? 1 : -1) * Math.ceil(i / 2) * h;
    if (dy !== 0) s.style.transform = `translateY(${dy}px)`;
    placed.push(shifted(b, dy));
  }
}

const shifted = (b: Box, dy: number): Box => ({ left: b.left, right: b.right, top: b.top + dy, bottom: b.bottom + dy });

/**
 * Keep a pane's labels apart whenever they may have moved relative to each other (a zoom) or
 * been drawn (a layer added), once per frame at most: the grid's labels thinned per axis, the
 * envelope's tangency labels spread.
 */
export function declutter(map: L.Map): void {
  const box = map.getContainer();
  let asked = false;
  const run = () => {
    asked = false;
    for (const axis of ["x", "y"]) thin([...box.querySelectorAll<HTMLElement>(`.unbend-grid-label-${axis} span`)]);
    spread([...box.querySelectorAll<HTMLElement>(".unbend-tangency-label span")]);
  };
  const ask = () => {
    if (asked) return;
    asked = true;
    requestAnimationFrame(run);
  };
  map.on("zoomend resize", ask);
  // Only a label it keeps apart: a drag's frames add paths and residuals, and each run costs a layout.
  map.on("layeradd", (e: L.LayerEvent) => {
    const icon = (e.layer.options as L.MarkerOptions | undefined)?.icon as L.DivIcon | undefined;
    if (LABELS.test(icon?.options.className ?? "")) ask();
  });
}

/** The labels declutter keeps apart, by their icons' class. */
const LABELS = /\bunbend-(grid|tangency)-label\b/;
