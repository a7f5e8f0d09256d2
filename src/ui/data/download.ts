/** How long an object URL stays alive after its click: the browser has started the download by then. */
const REVOKE_AFTER_MS = 10_000;

/**
 * Offer a text as a file download: a Blob, an object URL (the page's CSP allows blob:) and a
 * click on an `<a download>` that is never attached to the page.
 */
export function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  a.rel = "noopener";
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), REVOKE_AFTER_MS);
}
