/** Files into the app: the panes' open buttons, a pane as a drop target, and the page's drops beside the panes. */
import { el } from "../dom";

/** What the open buttons offer: the image formats the decoder reads. */
const ACCEPT_IMAGES = "image/png,image/jpeg,image/webp,image/tiff,.tif,.tiff";

/** Files a drop hands to the Data menu rather than to a pane's image. */
const isDataFile = (f: File) => /\.(json|points|csv|tsv|txt)$/i.test(f.name);

/** The strip's bar: its open button, and how to drop an image instead. */
export function stripImageBar(open: (files: File[]) => void): HTMLElement {
  return el(
    "div",
    { class: "unbend-setup unbend-image-bar" },
    fileButton("open-strip-image", "open strip image…", ACCEPT_IMAGES, open),
    el("span", { class: "unbend-hint" }, "or drop a PNG, JPEG, WebP or TIFF on the strip"),
  );
}

/** The map's bar: its open button (images and world files), how to drop them instead, and `below` under it (the placement's place). */
export function mapImageBar(open: (files: File[]) => void, below: HTMLElement): HTMLElement {
  return el(
    "div",
    {},
    el(
      "div",
      { class: "unbend-setup unbend-image-bar" },
      fileButton("open-map-image", "open map image…", `${ACCEPT_IMAGES},.tfw,.tifw,.jgw,.pgw,.wld`, open),
      el("span", { class: "unbend-hint" }, "or drop an image (and its world file) on the map"),
    ),
    below,
  );
}

/** A button (a label over a hidden file input) that hands the files picked to `open`. */
function fileButton(id: string, text: string, accept: string, open: (files: File[]) => void): HTMLElement {
  const input = el("input", { type: "file", id, accept, class: "unbend-file-input", multiple: "" });
  input.addEventListener("change", () => {
    const files = [...(input.files ?? [])];
    input.value = "";
    if (files.length) open(files);
  });
  return el("label", { for: id, class: "unbend-file-label" }, text, input);
}

/** Files dropped on `box`: its images to `open`, data files (a project, .points, CSV) to `dropData`. */
export function dropTarget(box: HTMLElement, open: (files: File[]) => void, dropData: (files: File[]) => void): void {
  const has = (e: DragEvent) => e.dataTransfer?.types.includes("Files") ?? false;
  box.addEventListener("dragover", (e) => {
    if (!has(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = "copy";
    box.classList.add("unbend-drop");
  });
  box.addEventListener("dragleave", () => box.classList.remove("unbend-drop"));
  box.addEventListener("drop", (e) => {
    box.classList.remove("unbend-drop");
    if (!has(e)) return;
    e.preventDefault();
    e.stopPropagation(); // the page's own drop (data files) is for drops off the panes
    const files = [...(e.dataTransfer?.files ?? [])];
    const data = files.filter(isDataFile),
      images = files.filter((f) => !isDataFile(f));
    if (data.length) dropData(data);
    if (images.length) open(images);
  });
}

/**
 * A file dropped beside the panes would make the browser leave the app to show it: the Data menu
 * takes it instead (`dropData`, which says what it cannot read), until `signal` ends the listeners.
 */
export function catchStrayDrops(dropData: (files: File[]) => void, signal: AbortSignal): void {
  window.addEventListener(
    "dragover",
    (e) => {
      if (e.dataTransfer?.types.includes("Files")) e.preventDefault();
    },
    { signal },
  );
  window.addEventListener(
    "drop",
    (e) => {
      if (!e.dataTransfer?.types.includes("Files")) return;
      e.preventDefault();
      const files = [...e.dataTransfer.files];
      if (files.length) dropData(files);
    },
    { signal },
  );
}
