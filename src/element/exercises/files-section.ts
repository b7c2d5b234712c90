import { exportJson, importJson, MAX_IMPORT_LENGTH } from "../../model/export-json";
import { h, setFlag, setText } from "../../dom/elements";
import { toolButton } from "../layout";
import type { PanelHost } from "../panel-host";
import { openState } from "../../model/motion-commands";
import { downloadBlob, downloadMessage } from "./download";
import { buttonRow, subsection, type ExerciseSection } from "./section";

/**
 * Files: "Export JSON" (quintic-hermite.json, the state) and "Import JSON" (a hidden file
 * input): a good file is applied as an undoable change; a bad one shows an alert here and the
 * current state stays. Pictures are the toolbar's Export (PNG, SVG, TikZ).
 */
export class FilesSection implements ExerciseSection {
  readonly root: HTMLElement;
  readonly #exportJsonButton = toolButton("Export JSON", "Save the applet's state as quintic-hermite.json");
  readonly #importButton = toolButton("Import JSON", "Load a state saved with Export JSON");
  /** Never shown or focused itself: the Import JSON button opens its file chooser. */
  readonly #file = h("input", { type: "file", accept: ".json,application/json", hidden: true, tabindex: "-1" });
  readonly #alert = h("p", { class: "alert ex-alert", role: "alert", hidden: true });
  readonly #status = h("p", { class: "readout ex-note", role: "status" });

  constructor(private readonly host: PanelHost) {
    this.#exportJsonButton.addEventListener("click", () => this.#offer(exportJson(this.host.state()), "application/json", "quintic-hermite.json"));
    this.#importButton.addEventListener("click", () => {
      if (!this.host.readonly()) this.#file.click();
    });
    this.#file.addEventListener("change", () => void this.#importFile());
    this.root = subsection("Files", "ex-files", null, [buttonRow([this.#exportJsonButton, this.#importButton]), this.#file, this.#alert, this.#status]);
  }

  async #importFile(): Promise<void> {
    const file = this.#file.files?.[0];
    this.#file.value = ""; // choosing the same file again fires change again
    if (!file || this.host.readonly()) return;
    // A UTF-8 file of n bytes has at least n/3 UTF-16 units: far too large files are refused unread.
    if (file.size > 3 * MAX_IMPORT_LENGTH) return this.#fail(`import: file too large (${file.size} bytes)`, file.name);
    let text: string;
    try {
      text = await file.text();
    } catch (e) {
      return this.#fail(`import: could not read the file (${e instanceof Error ? e.message : String(e)})`, file.name);
    }
    const r = importJson(text);
    if (!r.ok) return this.#fail(r.error, file.name);
    this.#alert.hidden = true;
    setText(this.#alert, "");
    this.host.commit(openState(r.value), "change");
    setText(this.#status, `Imported ${file.name}.`);
  }

  /** Offers `text` (of MIME type `type`) as the download `filename` and says so. */
  #offer(text: string, type: string, filename: string): void {
    downloadBlob(this.root, new Blob([text], { type }), filename);
    setText(this.#status, downloadMessage(filename));
  }

  #fail(message: string, name: string): void {
    setText(this.#status, "");
    setText(this.#alert, `Could not import ${name}: ${message.replace(/^import: /, "")}. The curve is unchanged.`);
    this.#alert.hidden = false;
  }

  update(): void {
    setFlag(this.#importButton, "disabled", this.host.readonly());
  }
}
