/** The image formats the app opens, told by their first bytes (not by the file's name). */
export type ImageFormat = "png" | "jpeg" | "webp" | "tiff";

/** What each format is called in messages. */
export const FORMAT_NAMES: Record<ImageFormat, string> = { png: "PNG", jpeg: "JPEG", webp: "WebP", tiff: "TIFF" };

/** The format of a file from its first 12 bytes, or undefined when it is none of them. */
export function sniffFormat(b: Uint8Array): ImageFormat | undefined {
  const at = (i: number, ...xs: number[]) => xs.every((x, j) => b[i + j] === x);
  if (at(0, 0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a)) return "png";
  if (at(0, 0xff, 0xd8, 0xff)) return "jpeg";
  if (at(0, 0x52, 0x49, 0x46, 0x46) && at(8, 0x57, 0x45, 0x42, 0x50)) return "webp";
  // Classic TIFF (42) and BigTIFF (43), little- and big-endian.
  if (
    at(0, 0x49, 0x49, 0x2a, 0x00) ||
    at(0, 0x4d, 0x4d, 0x00, 0x2a) ||
    at(0, 0x49, 0x49, 0x2b, 0x00) ||
    at(0, 0x4d, 0x4d, 0x00, 0x2b)
  )
    return "tiff";
  return undefined;
}
