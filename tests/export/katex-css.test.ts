import { describe, expect, it } from 'vitest';
import { woff2Source } from '../../src/export/katex-css';

const BASE = 'https://host.example/app/assets/index.css';

describe('woff2Source', () => {
  it('picks the woff2 among the formats and resolves it against the stylesheet', () => {
    const src =
      'url("KaTeX_Main-Regular.woff2") format("woff2"), url("KaTeX_Main-Regular.woff") format("woff"), ' +
      'url(KaTeX_Main-Regular.ttf) format("truetype")';
    expect(woff2Source(src, BASE)).toBe('https://host.example/app/assets/KaTeX_Main-Regular.woff2');
  });

  it('keeps absolute and data: URLs', () => {
    expect(woff2Source('url(/node_modules/katex/dist/fonts/a.woff2) format("woff2")', BASE)).toBe(
      'https://host.example/node_modules/katex/dist/fonts/a.woff2',
    );
    expect(woff2Source("url('data:font/woff2;base64,d09GMg==') format('woff2')", BASE)).toBe(
      'data:font/woff2;base64,d09GMg==',
    );
  });

  it('is null without a woff2 source', () => {
    expect(woff2Source('url(a.woff) format("woff"), url(a.ttf) format("truetype")', BASE)).toBeNull();
  });
});
