import { h } from "../dom/elements";

/**
 * lesson.html: under each figure, the applet's own snippet (as written in the page) in a
 * disclosure, with a Copy snippet button, so an instructor can take any section's applet.
 */
function addSnippets(): void {
  for (const figure of document.querySelectorAll<HTMLElement>("figure.applet-figure")) {
    const applet = figure.querySelector("quintic-hermite-applet");
    if (!applet) continue;
    const attrs = [...applet.attributes].filter((a) => a.name !== "id").map((a) => (a.value === "" ? ` ${a.name}` : ` ${a.name}=${quoted(a.value)}`));
    const text = `<quintic-hermite-applet${attrs.join("")}></quintic-hermite-applet>`;
    const code = h("textarea", { class: "snippet-text", readonly: true, rows: 2, "aria-label": "Snippet" });
    code.value = text;
    const status = h("span", { class: "snippet-status", role: "status" });
    const copy = h("button", { type: "button", class: "page-button", text: "Copy snippet" });
    copy.addEventListener("click", async () => {
      try {
        await navigator.clipboard.writeText(text);
        status.textContent = "Copied.";
      } catch {
        code.select();
        status.textContent = "Selected: press Ctrl+C (⌘C) to copy.";
      }
    });
    figure.append(h("div", { class: "snippet" }, [copy, status, code]));
  }
}

/** An attribute value as HTML source: in double quotes, or single ones when it holds double quotes (JSON). */
function quoted(value: string): string {
  const v = value.replaceAll("&", "&amp;");
  return v.includes('"') ? `'${v.replaceAll("'", "&#39;")}'` : `"${v}"`;
}

addSnippets();
