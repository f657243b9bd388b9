// The questions for instructors (issue 18): the instructors' page lists every question, by part of the article, each
// with an iframe snippet of its own (axe checks that page, questions and all, in a11y.spec.ts); the example course page keeps a score table from the
// answer messages of its question's frame, and of that frame only, and axe finds nothing there. One page load
// each.
import type { Frame, Page } from '@playwright/test';
import { QUESTIONS, QUESTIONS_BY_SECTION } from '../../src/questions/index.ts';
import { SECTIONS } from '../../src/questions/types.ts';
import { axe, expect, strictPolicy, test } from './fixtures/index.ts';

const PREFIX = 'quaternion-explainer:';

test("the instructors' page lists every question by part, each with its snippet", async ({ page }) => {
  const policy = await strictPolicy(page);
  await page.goto(`${policy.base}instructors.html`);
  const entries = page.locator('#question-catalogue .question-entry');
  await expect(entries).toHaveCount(QUESTIONS.length);

  // Seven groups, each with its part's questions in order, and one snippet for the whole set.
  const groups = await page.locator('#question-catalogue > section').evaluateAll((sections) =>
    sections.map((s) => ({
      id: s.id,
      heading: s.querySelector('h3')?.textContent ?? '',
      setSnippet: s.querySelector(':scope > pre')?.textContent ?? '',
      ids: [...s.querySelectorAll('.question-entry h4 code')].map((c) => c.textContent),
    })),
  );
  expect(groups.map((g) => g.id)).toEqual(SECTIONS.map((s) => `questions-${s}`));
  for (const [i, s] of SECTIONS.entries()) {
    expect(groups[i]!.ids, s).toEqual(QUESTIONS_BY_SECTION[s].map((q) => q.id));
    expect(groups[i]!.heading, s).toMatch(s === 's7' ? /^Beyond the paper/ : new RegExp(`^§${s.slice(1)} `));
    expect(groups[i]!.setSnippet, s).toMatch(new RegExp(`^<iframe src="[^"]*/embed\\.html\\?questions=${s}&amp;seed=1" title="[^"]+" width="\\d+" height="\\d+"`));
  }

  // Each entry: its snippet names it, its demo link lands on that demo's card, and its example prompt is typeset.
  const facts = await entries.evaluateAll((list) =>
    list.map((e) => ({
      id: e.querySelector('h4 code')?.textContent ?? '',
      snippet: e.querySelector('pre')?.textContent ?? '',
      demoLink: e.querySelector('a[href^="#catalogue-"]')?.getAttribute('href') ?? '',
      formulas: [...e.querySelectorAll('.question-prompt > span')].filter((s) => s.querySelector('math')).length,
    })),
  );
  for (const [i, q] of QUESTIONS.entries()) {
    const f = facts[i]!;
    expect(f.id).toBe(q.id);
    expect(f.snippet, q.id).toMatch(new RegExp(`^<iframe src="[^"]*/embed\\.html\\?question=${q.id}&amp;seed=1" title="[^"]+"[^>]* loading="lazy" allowfullscreen></iframe>$`));
    expect(f.demoLink, q.id).toBe(`#catalogue-${q.demo}`);
    expect(f.formulas, `${q.id}: the prompt's formulas typeset`).toBe(q.variant(1).prompt.split('\\(').length - 1);
  }
  await expect(page.locator(`#catalogue-${QUESTIONS[0]!.demo}`)).toHaveCount(1);
  policy.expectClean();
});

/** Posts an answer message to the course page from the question's frame, as the frame's own code would. */
async function answerFromFrame(frame: Frame, message: Record<string, unknown>): Promise<void> {
  await frame.evaluate((m) => parent.postMessage(m, '*'), { type: `${PREFIX}answer`, version: 1, seed: 7, ...message });
}

async function scoreRows(page: Page): Promise<string[][]> {
  return page.locator('#scores tr').evaluateAll((rows) => rows.map((r) => [...r.children].map((c) => c.textContent ?? '')));
}

test("the example course page's score table: answers from its question's frame, and from nothing else", async ({ page, baseURL }) => {
  await page.goto('examples/course-page.html');
  const iframe = page.locator('#frame-question');
  const origin = new URL(baseURL!).origin;
  await expect(iframe).toHaveAttribute('src', `${origin}/embed.html?question=s4-j-about-i&seed=7&parentOrigin=${encodeURIComponent(origin)}`);
  await expect(page.getByRole('table', { name: 'Answers from the questions' })).toBeVisible();
  expect(await scoreRows(page)).toEqual([['No answer yet.']]);
  // The frame loads lazily, when it nears the screen.
  await iframe.scrollIntoViewIfNeeded();
  await expect.poll(() => page.frames().some((f) => f.url().includes('question=s4-j-about-i'))).toBe(true);
  const frame = page.frames().find((f) => f.url().includes('question=s4-j-about-i'))!;
  await frame.waitForLoadState();

  await answerFromFrame(frame, { question: 's4-j-about-i', correct: false, attempts: 1, answer: '(0, 1, 0)' });
  await expect(page.locator('#score-status')).toHaveText('s4-j-about-i: not yet right after 1 try');
  expect(await scoreRows(page)).toEqual([['s4-j-about-i', '1', 'not yet', '(0, 1, 0)']]);

  // The page itself (not the frame) claims an answer, and the frame sends a malformed one: neither counts.
  await page.evaluate((type) => window.postMessage({ type, version: 1, question: 's9-from-the-page', correct: true, attempts: 1, answer: 'x', seed: 7 }, '*'), `${PREFIX}answer`);
  await answerFromFrame(frame, { question: 's9-malformed', correct: 'yes', attempts: 1, answer: 'x' });
  await answerFromFrame(frame, { question: 's4-j-about-i', correct: true, attempts: 2, answer: { w: '(0, 0, 1)' } });
  await expect(page.locator('#score-status')).toHaveText('s4-j-about-i: right after 2 tries');
  expect(await scoreRows(page)).toEqual([['s4-j-about-i', '2', 'right', 'w = (0, 0, 1)']]);
  // axe on the course page's own markup: the frames hold embed pages, which the a11y tour checks on their own (with
  // frames in, axe also compares their landmarks across the frames).
  await page.locator('iframe').evaluateAll((frames) => frames.forEach((f) => f.remove()));
  await axe(page, 'the example course page with its score table');
});
