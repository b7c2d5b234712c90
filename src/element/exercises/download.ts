/**
 * Offers `text` as a file download: a Blob URL on a temporary <a download>, clicked, then
 * removed; the URL is revoked a little later (revoking at once can cancel the download).
 */
export function downloadText(parent: HTMLElement, text: string, type: string, filename: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  a.hidden = true;
  parent.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30_000);
}
