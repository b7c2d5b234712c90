import { downloadBlob } from "./exercises/download";

/** Saves a canvas as a PNG file through a temporary Blob URL and a download link (no network; see downloadBlob). */
export function exportCanvasPng(canvas: HTMLCanvasElement, fileName: string): void {
  canvas.toBlob((blob) => blob && downloadBlob(canvas.parentElement ?? document.body, blob, fileName), "image/png");
}
