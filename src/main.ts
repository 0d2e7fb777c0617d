import 'katex/dist/katex.min.css';
import './style.css';
import { renderEquation } from './ui/equation';
import { messages, storedLanguage, storeLanguage, t, type Language, type MessageKey } from './ui/i18n';

let lang: Language = storedLanguage();

function applyLanguage(): void {
  document.documentElement.lang = lang;
  for (const el of document.querySelectorAll<HTMLElement>('[data-i18n]')) {
    const key = el.dataset.i18n as MessageKey;
    if (key in messages[lang]) el.textContent = t(lang, key);
  }
  const toggle = document.getElementById('lang-toggle')!;
  toggle.textContent = t(lang, 'lang.toggle');
  toggle.setAttribute('aria-label', t(lang, 'lang.toggleLabel'));
  renderEquation(document.getElementById('equation')!, lang);
  const legend = document.getElementById('equation-legend')!;
  legend.replaceChildren(
    ...(['legend.products', 'legend.symbols'] as const).map((k) => {
      const p = document.createElement('p');
      p.textContent = t(lang, k);
      return p;
    }),
  );
}

document.getElementById('lang-toggle')!.addEventListener('click', () => {
  lang = lang === 'de' ? 'en' : 'de';
  storeLanguage(lang);
  applyLanguage();
});

applyLanguage();
