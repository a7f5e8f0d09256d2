/** The splitter between the panes and the tables: drag it (or use the arrow keys on it) to set the panes' height. */
import { el } from "../dom";

/** The panes are never shorter than this (CSS pixels): the zoom buttons and a readout still fit. */
const MIN_PANE_PX = 160;
/** Nor taller than the window less this, so the splitter stays on screen. */
const WINDOW_MARGIN_PX = 80;
/** An arrow key moves the splitter this far; with Shift, five times as far. */
const KEY_STEP_PX = 20;
const SHIFT_STEPS = 5;
/** The CSS variable the panes' height is read from (styles/page.css). */
const HEIGHT_VAR = "--unbend-pane-height";

/**
 * A horizontal separator (role=separator, focusable, its value the panes' height in CSS
 * pixels) under `panes`: dragging it or pressing ArrowUp / ArrowDown on it sets the height of
 * `boxes` (the panes), which the panes' maps follow (Framing's ResizeObserver). Until it is
 * moved the panes' height follows the window (styles/page.css). `signal` aborted: it stops following them.
 */
export function splitter(panes: HTMLElement, boxes: readonly HTMLElement[], signal: AbortSignal): HTMLElement {
  const bar = el("div", {
    class: "unbend-splitter",
    role: "separator",
    "aria-orientation": "horizontal",
    "aria-label": "pane height",
    "aria-valuemin": String(MIN_PANE_PX),
    tabindex: "0",
    title: "Drag to make the panes taller or shorter (or ArrowUp / ArrowDown here)",
  });
  const height = () => boxes[0]?.clientHeight ?? 0;
  const set = (h: number) => {
    const most = Math.max(MIN_PANE_PX, window.innerHeight - WINDOW_MARGIN_PX);
    panes.style.setProperty(HEIGHT_VAR, `${Math.round(Math.max(MIN_PANE_PX, Math.min(most, h)))}px`);
  };
  // The value follows the panes, however their height changes (the window, the splitter).
  const shown = new ResizeObserver(() => {
    bar.setAttribute("aria-valuenow", String(Math.round(height())));
    bar.setAttribute("aria-valuemax", String(Math.max(MIN_PANE_PX, window.innerHeight - WINDOW_MARGIN_PX)));
  });
  for (const b of boxes) shown.observe(b);
  signal.addEventListener("abort", () => shown.disconnect(), { once: true });
  let drag: { y: number; h: number } | undefined;
  bar.addEventListener("pointerdown", (e) => {
    if (e.button !== 0) return;
    e.preventDefault();
    drag = { y: e.clientY, h: height() };
    bar.setPointerCapture(e.pointerId);
    bar.classList.add("unbend-splitter-active");
  });
  bar.addEventListener("pointermove", (e) => {
    if (drag) set(drag.h + e.clientY - drag.y);
  });
  const end = (e: PointerEvent) => {
    if (!drag) return;
    drag = undefined;
    bar.classList.remove("unbend-splitter-active");
    if (bar.hasPointerCapture(e.pointerId)) bar.releasePointerCapture(e.pointerId);
  };
  bar.addEventListener("pointerup", end);
  bar.addEventListener("pointercancel", end);
  bar.addEventListener("keydown", (e) => {
    const sign = e.key === "ArrowUp" ? -1 : e.key === "ArrowDown" ? 1 : 0;
    if (!sign || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    e.stopPropagation();
    set(height() + sign * KEY_STEP_PX * (e.shiftKey ? SHIFT_STEPS : 1));
  });
  return bar;
}
