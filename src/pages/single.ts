// The single-file build's entry: the article, or one demo (or questions) alone when the address has ?demo=
// (?question=, ?questions=): the same file serves both, so it can be opened from disk or uploaded to an LMS as one file.
const alone = new URLSearchParams(location.search);
if (['demo', 'question', 'questions'].some((k) => alone.has(k))) void import('./embed.ts');
else void import('./article.ts');
