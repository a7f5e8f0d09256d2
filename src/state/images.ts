/** Every image a project names (each strip's and the map's), each with a way to put a changed one back. */
import type { ImageRef, Project } from "./project";
import { currentIndex, stripsOf, withStrips } from "./strips";

export interface ImageSlot {
  readonly ref: ImageRef;
  /** Where it is: "strip" with the strip's index in stripsOf, or "map". */
  readonly where: { readonly kind: "strip"; readonly index: number } | { readonly kind: "map" };
  /** The project with this image replaced by `next` (a world file or bounds it carries kept as given). */
  put(next: ImageRef): Project;
}

/** The images of `p`: every strip's in the project's order, then the map's image or raster. */
export function imagesOf(p: Project): ImageSlot[] {
  const strips = stripsOf(p),
    current = currentIndex(p);
  const out: ImageSlot[] = [];
  strips.forEach((s, index) => {
    const image = s.strip.image;
    if (!image) return;
    out.push({
      ref: image,
      where: { kind: "strip", index },
      put: (next) => {
        const copy = strips.slice();
        copy[index] = { ...s, strip: { ...s.strip, image: next } };
        return withStrips(p, copy, current);
      },
    });
  });
  const m = p.map;
  if (m.kind === "planar" && m.image)
    out.push({
      ref: m.image,
      where: { kind: "map" },
      put: (next) => ({ ...p, map: { ...m, image: next as typeof m.image & object } }),
    });
  if (m.kind === "geographic" && m.raster)
    out.push({
      ref: m.raster,
      where: { kind: "map" },
      put: (next) => ({ ...p, map: { ...m, raster: next as typeof m.raster & object } }),
    });
  return out;
}
