import type { FlightLine } from "../strip";
import type { ImageRef, Project } from "./project";
import type { Command } from "./commands";

/** Does the flight line's two points lie on the image (edges included)? */
export function lineFits(line: FlightLine, image: { width: number; height: number }): boolean {
  return [line.p0, line.p1].every(([c, r]) => c >= 0 && c <= image.width && r >= 0 && r <= image.height);
}

/** The horizontal line through the middle row, left to right: a new strip's first guess. */
export const middleLine = (line: FlightLine, image: { width: number; height: number }): FlightLine => ({
  ...line,
  p0: [0, image.height / 2],
  p1: [image.width, image.height / 2],
});

/**
 * Does the flight line stay when `image` opens on the strip? When it lies on the image, and
 * something holds it there: an image before, or points placed by it. A project with neither
 * (a new one) has only a placeholder line.
 */
export const keepsLine = (p: Project, image: { width: number; height: number }): boolean =>
  lineFits(p.strip.line, image) && (p.strip.image !== undefined || p.controls.length > 0 || p.targets.length > 0);

/**
 * Open a new strip image in the current project: the controls and targets keep their pixels;
 * the flight line too when it stays (keepsLine), else it becomes the middle row (see
 * middleLine; the caller says so).
 */
export const openStripImage =
  (image: ImageRef): Command =>
  (p: Project) => {
    const line = keepsLine(p, image) ? p.strip.line : middleLine(p.strip.line, image);
    return { ...p, strip: { ...p.strip, image, line } };
  };
