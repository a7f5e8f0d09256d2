/** The GeoTIFF export's dialog: the pixel size, the output size as it changes, then the worker with progress and Cancel. */
import { MAX_OUTPUT_BYTES, MAX_OUTPUT_SIDE, groundPixel, type StripGeometry } from "../../raster";
import { el } from "../dom";
import type { Solution } from "../fit/fitting";
import type { Pyramid } from "../image/messages";
import { download } from "./download";
import { exportNames } from "./exports";
import { exportSize } from "./geotiff-export";
import type { GeoTiffReply, GeoTiffRequest } from "./geotiff-messages";
import { runDialog } from "./import-dialog";

const MB = 1e6;

/** Whether the strip is grey (R = G = B) on its coarsest level: the size shown assumes one sample a pixel, else four. */
function looksGrey(pyramid: Pyramid): boolean {
  const level = pyramid.levels.at(-1)!;
  for (const c of level.chunks) {
    const ctx = new OffscreenCanvas(c.w, c.h).getContext("2d", { willReadFrequently: true })!;
    ctx.drawImage(c.bitmap, 0, 0);
    const d = ctx.getImageData(0, 0, c.w, c.h).data;
    for (let i = 0; i < d.length; i += 4) if (d[i] !== d[i + 1] || d[i + 1] !== d[i + 2]) return false;
  }
  return true;
}

/** The map's unit as the dialog names it. */
function unitOf(solution: Solution): string {
  const map = solution.project.map,
    km = solution.derived.map.kmPerUnit;
  return map.kind === "planar" ? map.units : km === 1 ? "km" : km === 0.001 ? "m" : "projection units";
}

/** The dialog's form and the parts of it the export reads and writes. */
interface GeoTiffForm {
  readonly form: HTMLFormElement;
  readonly pixel: HTMLInputElement;
  readonly nearest: HTMLInputElement;
  readonly size: HTMLElement;
  readonly problem: HTMLElement;
  readonly bar: HTMLProgressElement;
  readonly stage: HTMLElement;
  readonly ok: HTMLButtonElement;
  readonly cancel: HTMLButtonElement;
}

function geotiffForm(ground: number, unit: string, planar: boolean): GeoTiffForm {
  const pixel = el("input", {
    type: "number",
    id: "geotiff-pixel",
    min: "0",
    step: "any",
    value: String(ground),
    required: "",
  });
  const nearest = el("input", { type: "checkbox", id: "geotiff-nearest" });
  const size = el("p", { id: "geotiff-size", "aria-live": "polite" });
  const problem = el("p", { id: "geotiff-problem", class: "unbend-error", role: "alert" });
  const bar = el("progress", { id: "geotiff-progress", max: "1", value: "0", hidden: "" });
  const stage = el("span", { id: "geotiff-stage", class: "unbend-hint" });
  const ok = el("button", { type: "submit", id: "geotiff-ok" }, "Export");
  const cancel = el("button", { type: "button", id: "geotiff-cancel" }, "Cancel");
  const form = el(
    "form",
    { method: "dialog" },
    el("h2", { id: "geotiff-dialog-title" }, "Rectified strip (GeoTIFF)"),
    el(
      "p",
      {},
      el("label", { for: pixel.id }, `Pixel size (${unit} on the map) `),
      pixel,
      el("span", { class: "unbend-hint" }, ` the strip's own ground pixel is ${ground}`),
    ),
    el("p", {}, nearest, " ", el("label", { for: nearest.id }, "Nearest neighbour (default: bilinear)")),
    size,
    el(
      "p",
      { class: "unbend-hint" },
      `At most ${MAX_OUTPUT_SIDE} pixels a side and ${MAX_OUTPUT_BYTES / 1e9} GB uncompressed, as the command line's rectify. ` +
        (planar ? "A world file (.tfw) downloads beside it." : ""),
    ),
    problem,
    el("p", {}, bar, " ", stage),
    el("p", {}, ok, " ", cancel),
  );
  return { form, pixel, nearest, size, problem, bar, stage, ok, cancel };
}

/** Show the output's size for the pixel typed, and allow Export only when it can be written. */
function showSize(f: GeoTiffForm, geom: StripGeometry, bands: 1 | 3, depth: 8 | 16): void {
  const v = Number(f.pixel.value);
  const s = v > 0 ? exportSize(geom, v, bands, depth) : undefined;
  f.problem.textContent = "";
  if (!s) {
    f.size.textContent = v > 0 ? "The fit maps the strip nowhere finite." : "Give a pixel size above 0.";
    f.ok.disabled = true;
    return;
  }
  const kind = `${depth}-bit ${bands === 1 ? "grey" : "RGB and alpha"}`;
  f.size.textContent = `Output: ${s.grid.width} x ${s.grid.height} pixels, ${(s.bytes / MB).toFixed(1)} MB uncompressed (${kind}).`;
  if (s.problem) f.problem.textContent = `Too large: ${s.problem}; choose a larger pixel.`;
  f.ok.disabled = s.problem !== undefined;
}

/** What the worker is asked: the project, the choices, and the strip's full-resolution chunks. */
function requestOf(solution: Solution, pyramid: Pyramid, f: GeoTiffForm): GeoTiffRequest {
  const project = solution.project;
  const level = pyramid.levels[0]!;
  return {
    project,
    pixel: Number(f.pixel.value),
    nearest: f.nearest.checked,
    width: pyramid.width,
    height: pyramid.height,
    chunks: level.chunks.map((c) => ({ x: c.x, y: c.y, w: c.w, h: c.h, bitmap: c.bitmap })),
    ...(pyramid.source16
      ? { source16: { blob: pyramid.source16, name: project.strip.image?.name ?? "the strip" } }
      : {}),
  };
}

/** Download the GeoTIFF (and its world file) and say what was saved. */
function saveResult(
  solution: Solution,
  result: Extract<GeoTiffReply, { type: "done" }>,
  say: (t: string) => void,
): void {
  const names = exportNames(solution.project);
  download(names.geotiff, result.blob, "image/tiff");
  if (result.world) download(names.world, result.world, "text/plain");
  const g = result.grid;
  say(
    `Saved the rectified strip to ${names.geotiff}${result.world ? ` and its world file ${names.world}` : ""}: ` +
      `${g.width} x ${g.height} pixels of ${g.pixel} ${unitOf(solution)}, ${result.depth}-bit ${result.bands === 1 ? "grey" : "RGB"}, ` +
      `${(result.blob.size / MB).toFixed(1)} MB.`,
  );
}

/**
 * Ask for the pixel size and resampling, show the output's size as the pixel changes, and export
 * in the worker; Cancel (or Esc) during the export ends the worker, and nothing is downloaded.
 * `signal`'s abort (the app destroyed) does the same, silently. Every text goes in by textContent (el).
 */
export async function exportGeoTiff(
  solution: Solution,
  pyramid: Pyramid,
  say: (t: string, p?: boolean) => void,
  signal: AbortSignal,
) {
  const geom: StripGeometry = {
    fit: solution.fit,
    frame: solution.derived.strip,
    width: pyramid.width,
    height: pyramid.height,
  };
  const bands = looksGrey(pyramid) ? 1 : 3,
    depth = pyramid.source16 ? 16 : 8;
  const f = geotiffForm(groundPixel(geom), unitOf(solution), solution.project.map.kind === "planar");
  const update = () => showSize(f, geom, bands, depth);
  let worker: Worker | undefined;
  const result = await runDialog<Extract<GeoTiffReply, { type: "done" }>>(
    "geotiff-dialog",
    f.form,
    f.cancel,
    (finish) => {
      f.pixel.addEventListener("input", update);
      update();
      f.form.addEventListener("submit", (e) => {
        e.preventDefault();
        if (worker || f.ok.disabled) return;
        f.ok.disabled = f.pixel.disabled = f.nearest.disabled = true;
        f.bar.hidden = false;
        worker = new Worker(new URL("./geotiff-worker.ts", import.meta.url), { type: "module" });
        worker.onmessage = (m: MessageEvent<GeoTiffReply>) => {
          const r = m.data;
          if (r.type === "progress") {
            f.bar.value = r.fraction;
            f.stage.textContent = `${r.stage}, ${Math.round(100 * r.fraction)}%`;
          } else if (r.type === "done") finish(r);
          else {
            worker?.terminate();
            worker = undefined;
            f.problem.textContent = `Not exported: ${r.message}.`;
            f.bar.hidden = true;
            f.stage.textContent = "";
            f.pixel.disabled = f.nearest.disabled = false;
            update();
          }
        };
        worker.postMessage(requestOf(solution, pyramid, f)); // the bitmaps are cloned: the page keeps its own
      });
      return f.pixel;
    },
    signal,
  );
  worker?.terminate();
  if (signal.aborted) return;
  if (!result) {
    say(
      worker
        ? "Cancelled the GeoTIFF export: its worker was stopped, and nothing was downloaded."
        : "Cancelled: no GeoTIFF exported.",
    );
    return;
  }
  saveResult(solution, result, say);
}
