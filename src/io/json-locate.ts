import { childPath, lineAt } from "./json-guard";

/**
 * The 1-based line where the value at a JSON path ("project.controls[2].map[0]") starts in a
 * file's text, or undefined when the path is not there (a missing field: the caller names its
 * parent). A flat scan with an explicit stack, for text that has already parsed.
 */
export function lineOfPath(text: string, target: string): number | undefined {
  if (target === "") return 1;
  interface Level {
    readonly path: string;
    readonly array: boolean;
    index: number;
    key?: string;
  }
  const stack: Level[] = [];
  let expectKey = false;
  const valuePath = (): string | undefined => {
    const top = stack[stack.length - 1];
    if (!top) return "";
    return top.array
      ? childPath(top.path, top.index)
      : top.key === undefined
        ? undefined
        : childPath(top.path, top.key);
  };
  for (let i = 0; i < text.length; i++) {
    const c = text[i]!;
    if (c === " " || c === "\n" || c === "\r" || c === "\t" || c === ",") {
      if (c === ",") {
        const top = stack[stack.length - 1];
        if (top?.array) top.index++;
        else expectKey = true;
      }
      continue;
    }
    if (c === ":") continue;
    if (c === '"') {
      let j = i + 1;
      while (j < text.length && text[j] !== '"') j += text[j] === "\\" ? 2 : 1;
      const top = stack[stack.length - 1];
      if (expectKey && top && !top.array) {
        top.key = JSON.parse(text.slice(i, j + 1)) as string;
        expectKey = false;
      } else if (valuePath() === target) return lineAt(text, i);
      i = j;
      continue;
    }
    if (c === "}" || c === "]") {
      stack.pop();
      continue;
    }
    const here = valuePath();
    if (here === target) return lineAt(text, i);
    if (c === "{" || c === "[") {
      stack.push({ path: here ?? "", array: c === "[", index: 0 });
      expectKey = c === "{";
      continue;
    }
    // A bare literal (number, true, false, null): skip to its end.
    while (i + 1 < text.length && !/[\s,\]}]/.test(text[i + 1]!)) i++;
  }
  return undefined;
}
