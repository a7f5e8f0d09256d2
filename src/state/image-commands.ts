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
 * Open a new strip image in the current project: the controls and targets keep their pixels;
 * the flight line too when it lies on the new image, else it becomes the middle row (see
 * lineFits, middleLine; the caller says so).
 */
export const openStripImage =
  (image: ImageRef): Command =>
  (p: Project) => {
    const line = lineFits(p.strip.line, image) ? p.strip.line : middleLine(p.strip.line, image);
    return { ...p, strip: { ...p.strip, image, line } };
  };
