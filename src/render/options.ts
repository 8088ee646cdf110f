/**
 * Options shared by the LaTeX and text renderers (the contract's `opts`). Every field has a default,
 * so a caller passes only what it changes.
 */
import type { Lang } from '../i18n/lang';

export interface RenderOptions {
  /** 'sum' prints s + xi + yj + zk, 'bracket' prints [s, (x, y, z)] (the paper's two notations). */
  readonly notation: 'sum' | 'bracket';
  /** 'exact' uses the algebra's printers, 'decimal' rounds every exact value to `digits` places. */
  readonly numbers: 'exact' | 'decimal';
  /** Language of words and numbers: German uses the decimal comma. */
  readonly lang: Lang;
  /** Mark ids to highlight (LaTeX with marks 'html' adds the class `qlab-highlight`). */
  readonly highlight?: readonly string[];
  /** 'html' wraps marks in \htmlClass for the browser; 'none' is plain LaTeX for export. */
  readonly marks?: 'html' | 'none';
  /** Show zero components of quaternions in the sum notation (the paper's 1 + 0i + j + k). */
  readonly showZeros?: boolean;
  /** Decimal places in 'decimal' mode (trailing zeros are dropped). */
  readonly digits?: number;
  /** How trig atoms of rational multiples of π print: cos(22.5°) or cos(π/8). */
  readonly angles?: 'degrees' | 'radians';
}

export interface ResolvedOptions {
  readonly notation: 'sum' | 'bracket';
  readonly numbers: 'exact' | 'decimal';
  readonly lang: Lang;
  readonly highlight: ReadonlySet<string>;
  readonly marks: 'html' | 'none';
  readonly showZeros: boolean;
  readonly digits: number;
  readonly angles: 'degrees' | 'radians';
  /** ',' in German, '.' in English */
  readonly decimalSeparator: string;
}

/** The paper's course works in degrees and German; our default language for tools is English. */
export const DEFAULT_OPTIONS: RenderOptions = { notation: 'sum', numbers: 'exact', lang: 'en' };

/** Four places: enough to tell √3/2 = 0.866 from 0.87, short enough for a slide. */
export const DEFAULT_DIGITS = 4;

export function resolveOptions(opts: Partial<RenderOptions> = {}): ResolvedOptions {
  const lang = opts.lang ?? DEFAULT_OPTIONS.lang;
  return {
    notation: opts.notation ?? DEFAULT_OPTIONS.notation,
    numbers: opts.numbers ?? DEFAULT_OPTIONS.numbers,
    lang,
    highlight: new Set(opts.highlight ?? []),
    marks: opts.marks ?? 'none',
    showZeros: opts.showZeros ?? false,
    digits: opts.digits ?? DEFAULT_DIGITS,
    angles: opts.angles ?? 'degrees',
    decimalSeparator: lang === 'de' ? ',' : '.',
  };
}
