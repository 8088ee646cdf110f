import { describe, expect, it } from 'vitest';
import { isLang, langFromNavigator } from '../../src/i18n/lang';

describe('langFromNavigator', () => {
  it.each([
    [['de-DE', 'en'], 'de'],
    [['de'], 'de'],
    [['en-GB', 'de'], 'en'],
    [['fr-FR', 'de-AT'], 'de'],
    [['fr-FR'], 'en'],
    [[], 'en'],
  ] as const)('%j → %s', (languages, expected) => {
    expect(langFromNavigator(languages)).toBe(expected);
  });
});

describe('isLang', () => {
  it('accepts only de and en', () => {
    expect(isLang('de')).toBe(true);
    expect(isLang('en')).toBe(true);
    expect(isLang('fr')).toBe(false);
    expect(isLang(undefined)).toBe(false);
  });
});
