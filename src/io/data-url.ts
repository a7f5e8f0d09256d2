/** Images carried inside a project file as data: URLs (base64), so one file holds everything. */

/** A scan can be large: 300 MB of base64 is about 225 MB of image. */
export const MAX_DATA_URL_CHARS = 300 * 1024 * 1024;

const DATA_URL = /^data:image\/(png|jpeg|webp|gif|bmp|tiff|avif|svg\+xml);base64,/;
const BASE64_TAIL = /^[A-Za-z0-9+/]*={0,2}$/;

/** Why text is not an embedded image (a base64 data: URL of an image type), or undefined when it is. */
export function dataUrlProblem(text: string): string | undefined {
  if (text.length > MAX_DATA_URL_CHARS) return `is longer than ${MAX_DATA_URL_CHARS} characters`;
  const head = DATA_URL.exec(text.slice(0, 64));
  if (!head) return "should be a data: URL of an image, data:image/png;base64,...";
  const body = text.slice(head[0].length);
  if (body.length % 4 !== 0 || !BASE64_TAIL.test(body))
    return "is not valid base64 after the data:image/...;base64, prefix";
  return undefined;
}

/** Why an image `src` may not be used: relative paths and data: URLs are fine, scripts are not. */
export function imageSrcProblem(src: string): string | undefined {
  if (src.startsWith("data:")) return dataUrlProblem(src);
  if (src.length > 2000) return "is longer than 2000 characters";
  if (/^[a-z][a-z0-9+.-]*:/i.test(src) && !/^https?:/i.test(src) && !/^blob:/i.test(src))
    return `has a scheme unbend does not load images from ('${src.slice(0, 20)}')`;
  return undefined;
}

/**
 * The bytes of an embedded image (a data: URL that dataUrlProblem accepts) and its MIME type,
 * decoded here rather than fetched (the page's CSP allows no fetch of data: URLs).
 */
export function dataUrlBytes(text: string): { type: string; bytes: Uint8Array } {
  const why = dataUrlProblem(text);
  if (why) throw new Error(`the embedded image ${why}`);
  const comma = text.indexOf(",");
  const type = text.slice(5, text.indexOf(";"));
  const raw = atob(text.slice(comma + 1));
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
  return { type, bytes };
}

/** Bytes as base64 between calls of String.fromCharCode: this many at a time (an argument list has limits). */
const BASE64_CHUNK = 0x8000;

/** An image's bytes as a data: URL (base64), for embedding in a project file. */
export function toDataUrl(type: string, bytes: Uint8Array): string {
  let raw = "";
  for (let i = 0; i < bytes.length; i += BASE64_CHUNK)
    raw += String.fromCharCode(...bytes.subarray(i, i + BASE64_CHUNK));
  return `data:${type};base64,${btoa(raw)}`;
}
