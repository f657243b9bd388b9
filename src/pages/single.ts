// The single-file build's entry: the article, or one demo (or questions) alone when the address has ?demo=
// (?question=, ?questions=), or the instructors' page with ?page=instructors: the same file serves them all, so it can
// be opened from disk or uploaded to an LMS as one file.
const alone = new URLSearchParams(location.search);
if (alone.get('page') === 'instructors') void showInstructors();
else if (['demo', 'question', 'questions'].some((k) => alone.has(k))) void import('./embed.ts');
else void import('./article.ts');

/**
 * The instructors' page, which the build put in an inert <template> at the end of the article (vite.config.ts says
 * why): it takes the article's place in the body, then its script fills its lists as on the folder build's page.
 */
async function showInstructors(): Promise<void> {
  const template = document.getElementById('page-instructors');
  if (!(template instanceof HTMLTemplateElement)) return;
  document.title = template.dataset.title ?? document.title;
  document.body.replaceChildren(template.content);
  // The class that kept the article out of sight while the file was read (vite.config.ts: HIDE_ARTICLE).
  document.documentElement.classList.remove('page-instructors');
  // The browser looked for the address's #fragment before the page was there.
  if (location.hash) document.getElementById(decodeURIComponent(location.hash.slice(1)))?.scrollIntoView();
  await import('./instructors.ts');
}
