/**
 * The app's two languages, and words given in both: the one type for every
 * declaration that carries its own labels (parameters, render settings,
 * quiz questions, shader-lab stages). Messages with placeholders live in the
 * tables of src/ui/i18n.ts; both are checked for both languages by tests.
 */
export type Language = 'de' | 'en';

export type Text = Readonly<Record<Language, string>>;
