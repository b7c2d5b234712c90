/**
 * A small well-formedness check for the SVG export (vitest runs in Node, without DOMParser):
 * an optional XML declaration, then elements whose start and end tags balance, attributes
 * name="value" with no raw < or " inside and only the five predefined entities, and text
 * without raw < or bare &. Returns null when well-formed, else what is wrong.
 */
export function xmlProblem(xml: string): string | null {
  const body = xml.replace(/^<\?xml version="1\.0" encoding="UTF-8"\?>\n/, "");
  const entity = /&(?!(amp|lt|gt|quot|#39);)/;
  const stack: string[] = [];
  let roots = 0;
  const tag = /<(\/?)([A-Za-z][\w-]*)((?:\s+[A-Za-z][\w:-]*="[^"<]*")*)\s*(\/?)>/y;
  let i = 0;
  while (i < body.length) {
    const lt = body.indexOf("<", i);
    const text = body.slice(i, lt < 0 ? body.length : lt);
    if (entity.test(text) || text.includes(">")) return `bad text at ${i}: ${text.slice(0, 40)}`;
    if (text.trim() !== "" && stack.length === 0) return `text outside the root at ${i}`;
    if (lt < 0) break;
    tag.lastIndex = lt;
    const m = tag.exec(body);
    if (!m) return `bad tag at ${lt}: ${body.slice(lt, lt + 60)}`;
    const [, close, name, attrs, selfClose] = m;
    if (entity.test(attrs)) return `bad entity in the attributes of <${name}> at ${lt}`;
    const names = [...attrs.matchAll(/([A-Za-z][\w:-]*)=/g)].map((a) => a[1]);
    if (new Set(names).size !== names.length) return `repeated attribute in <${name}> at ${lt}`;
    if (close) {
      if (stack.pop() !== name) return `unbalanced </${name}> at ${lt}`;
    } else if (!selfClose) {
      if (stack.length === 0) roots++;
      stack.push(name);
    } else if (stack.length === 0) roots++;
    i = tag.lastIndex;
  }
  if (stack.length > 0) return `unclosed <${stack[stack.length - 1]}>`;
  return roots === 1 ? null : `${roots} root elements`;
}
