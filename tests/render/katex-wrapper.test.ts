// renderMath in Node with a minimal stand-in for the DOM calls KaTeX makes (createElement,
// createElementNS, createTextNode, createDocumentFragment, appendChild, setAttribute): it renders
// HTML and MathML, and on bad LaTeX shows the source as text, never an error as HTML.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { renderMath } from '../../src/render/katex';

class FakeNode {
  children: FakeNode[] = [];
  attributes: Record<string, string> = {};
  style: Record<string, string> = {};
  className = '';
  private text = '';
  readonly classList = {
    add: (c: string) => void (this.className = `${this.className} ${c}`.trim()),
    remove: (c: string) =>
      void (this.className = this.className
        .split(' ')
        .filter((x) => x !== c)
        .join(' ')),
    contains: (c: string) => this.className.split(' ').includes(c),
  };
  constructor(readonly tagName: string) {}
  appendChild(child: FakeNode): FakeNode {
    if (child.tagName === '#fragment') this.children.push(...child.children);
    else this.children.push(child);
    return child;
  }
  setAttribute(name: string, value: string): void {
    this.attributes[name] = value;
  }
  get textContent(): string {
    return this.text + this.children.map((c) => c.textContent).join('');
  }
  set textContent(value: string) {
    this.text = value;
    this.children = [];
  }
  find(tag: string): FakeNode | null {
    if (this.tagName === tag) return this;
    for (const c of this.children) {
      const hit = c.find(tag);
      if (hit) return hit;
    }
    return null;
  }
  findClass(cls: string): FakeNode | null {
    if (this.className.split(' ').includes(cls)) return this;
    for (const c of this.children) {
      const hit = c.findClass(cls);
      if (hit) return hit;
    }
    return null;
  }
}

const fakeDocument = {
  createElement: (tag: string) => new FakeNode(tag),
  createElementNS: (_ns: string, tag: string) => new FakeNode(tag),
  createTextNode: (text: string) => {
    const n = new FakeNode('#text');
    n.textContent = text;
    return n;
  },
  createDocumentFragment: () => new FakeNode('#fragment'),
};

const g = globalThis as { document?: unknown };
let saved: unknown;
beforeEach(() => {
  saved = g.document;
  g.document = fakeDocument;
});
afterEach(() => {
  g.document = saved;
});

describe('renderMath', () => {
  it('renders HTML and MathML (for screen readers), with \\htmlClass marks', () => {
    const el = new FakeNode('div');
    const result = renderMath(
      el as unknown as HTMLElement,
      '\\htmlClass{qlab-mark qlab-mark-t1}{i} + \\frac{\\sqrt{3}}{2}',
      {
        displayMode: true,
      },
    );
    expect(result).toEqual({ ok: true });
    expect(el.findClass('katex-display')).not.toBeNull();
    expect(el.find('math')).not.toBeNull();
    expect(el.findClass('qlab-mark-t1')).not.toBeNull();
  });

  it('shows the source as text on an error and marks the element', () => {
    const el = new FakeNode('div');
    const source = '\\frac{1}{<img src=x onerror=alert(1)>';
    const result = renderMath(el as unknown as HTMLElement, source);
    expect(result.ok).toBe(false);
    expect(el.textContent).toBe(source);
    expect(el.children).toEqual([]);
    expect(el.classList.contains('qlab-math-error')).toBe(true);
  });

  it('does not trust other HTML commands such as \\href (no link is made)', () => {
    const el = new FakeNode('div');
    renderMath(el as unknown as HTMLElement, '\\href{javascript:alert(1)}{x}');
    expect(el.find('a')).toBeNull();
    const attributes = (n: FakeNode): string[] => [
      ...Object.keys(n.attributes),
      ...n.children.flatMap(attributes),
    ];
    expect(attributes(el)).not.toContain('href');
  });
});
