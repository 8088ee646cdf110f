// Beamer output as KaTeX can check it: the align* blocks without what only Beamer knows (the
// overlay commands around cells, the explanations between rows, the frame's skip settings).

/** `\onslide<…>{body}` replaced by `body` (braces balanced). */
export function withoutOverlays(tex: string): string {
  let out = '';
  let i = 0;
  for (;;) {
    const at = tex.indexOf('\\onslide<', i);
    if (at < 0) return out + tex.slice(i);
    const open = tex.indexOf('{', at);
    let depth = 0;
    let close = open;
    do {
      if (tex[close] === '{') depth++;
      else if (tex[close] === '}') depth--;
      close++;
    } while (depth > 0);
    out += tex.slice(i, at) + withoutOverlays(tex.slice(open + 1, close - 1));
    i = close;
  }
}

/** The align* blocks of a fragment, each as KaTeX-ready math. */
export function alignBlocks(fragment: string): string[] {
  return [...fragment.matchAll(/\\begin\{align\*\}[\s\S]*?\\end\{align\*\}/g)].map((m) =>
    withoutOverlays(m[0])
      .split('\n')
      .filter((line) => !line.startsWith('\\intertext{'))
      .join('\n')
      .replace(/ \\\\\n\\end\{align\*\}$/, '\n\\end{align*}'),
  );
}
