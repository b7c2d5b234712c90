/**
 * Offers `blob` as a file download: a Blob URL on a temporary <a download> in `parent`, clicked,
 * then removed; the URL is revoked a little later (revoking at once can cancel the download).
 */
export function downloadBlob(parent: Element, blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  a.hidden = true;
  parent.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30_000);
}

/**
 * What to say after offering `filename` for download — only what is known to have happened: the
 * file was handed to the browser. Inside a frame (an LMS page) the frame may forbid downloads
 * without any error reaching the page, so it says what to do if nothing arrives.
 */
export function downloadMessage(filename: string): string {
  const framed = globalThis.top !== globalThis.self;
  return framed
    ? `Offered ${filename} as a download. If nothing arrives, this course page blocks downloads here: open the applet in its own tab.`
    : `Offered ${filename} as a download (see your browser's downloads).`;
}
