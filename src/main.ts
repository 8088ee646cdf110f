import './ui/styles.css';
import { isLang, langFromNavigator, type Lang } from './i18n/lang';
import { renderHome } from './ui/home';

const LANG_KEY = 'qlab.lang';

function initialLang(): Lang {
  const fromUrl = new URLSearchParams(location.search).get('lang');
  if (isLang(fromUrl)) return fromUrl;
  const stored = localStorage.getItem(LANG_KEY);
  return isLang(stored) ? stored : langFromNavigator(navigator.languages);
}

const root = document.getElementById('app');
if (root) {
  let release = () => {};
  const show = (lang: Lang) => {
    localStorage.setItem(LANG_KEY, lang);
    release();
    release = renderHome(root, lang, show);
  };
  show(initialLang());
}
