import katex from 'katex';
import { t, type Language } from './i18n';

/** The lecture's equation in TeX, with the three parts labelled in the chosen language. */
export function lectureEquationTeX(lang: Language): string {
  const label = (key: 'equation.ambient' | 'equation.diffuse' | 'equation.specular') => `\\text{${t(lang, key)}}`;
  return (
    `I = \\underbrace{I_a \\cdot k_a}_{${label('equation.ambient')}}` +
    ` + \\sum_{i=1}^{m} f_{att_i} \\cdot \\Big(` +
    `\\underbrace{I_{d_i} \\cdot k_d \\cdot \\max(0,\\, N \\cdot L_i)}_{${label('equation.diffuse')}}` +
    ` + \\underbrace{I_{s_i} \\cdot k_s \\cdot \\max(0,\\, R_i \\cdot V)^n}_{${label('equation.specular')}}\\Big)`
  );
}

export function renderEquation(el: HTMLElement, lang: Language): void {
  katex.render(lectureEquationTeX(lang), el, { displayMode: true, throwOnError: true, output: 'htmlAndMathml' });
}
