// The questions in the browser (issue 18): predict-then-reveal end to end in two demos, a wrong then a right
// answer, bad input, progress kept across a reload and reset, the phone layout and axe, all on one article load;
// then one question embedded in a course page, reporting its answers, and the same with storage blocked. The
// expected answers and the mistakes' feedback come from the questions' own definitions, with the test's seed.
import type { Page } from '@playwright/test';
import { findQuestion } from '../../src/questions/index.ts';
import type { Field, QuestionDef, Variant } from '../../src/questions/types.ts';
import { typed } from '../unit/questions/forms.ts';
import { axe, expect, test } from './fixtures/index.ts';

const SEED = 7;

function variantOf(id: string): { def: QuestionDef; variant: Variant; fields: readonly Field[] } {
  const def = findQuestion(id);
  if (!def) throw new Error(`no question ${id}`);
  const variant = def.variant(SEED);
  return { def, variant, fields: variant.answer.type === 'fields' ? variant.answer.fields : [] };
}

const card = (page: Page, id: string) => page.locator(`[data-question="${id}"]`);

/** Scrolls to a question's block until its cards are made (as it nears the viewport, while the demos above it grow), then to the question. */
async function open(page: Page, id: string): Promise<void> {
  const block = page.locator(`section.questions[data-questions~="${id}"]`);
  await expect
    .poll(async () => {
      await block.scrollIntoViewIfNeeded();
      return card(page, id).count();
    })
    .toBe(1);
  await card(page, id).scrollIntoViewIfNeeded();
  await expect(card(page, id).getByRole('button', { name: 'Check' })).toBeVisible();
}

test('in the article: predict then reveal in two demos, a wrong then a right answer, bad input, progress kept and reset, phones, axe', async ({ page }) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto(`index.html?seed=${SEED}#demo-rotate-vector`);

  // ---- a prediction (rotate-vector): the view and the result hide until Reveal
  const jAboutI = variantOf('s4-j-about-i');
  const w = jAboutI.fields[0]!;
  const q1 = card(page, 's4-j-about-i');
  await open(page, 's4-j-about-i');
  await expect(q1.locator('.question-kind')).toHaveText('Predict, then reveal');
  await q1.locator('input').focus();
  const rv = page.locator('#demo-rotate-vector');
  await expect(rv.locator('.view-concealed')).toBeVisible();
  await expect(rv.locator('.demo-panes')).toBeHidden();
  await expect(rv.locator('.readout-concealed').first()).toContainText('Hidden until you answer');
  await expect(rv.locator('.demo-summary')).toHaveText('The result is hidden until you answer the question below.');
  // Bad input: a message beside the field, no try counted, the text kept.
  await q1.locator('input').fill('(0, 1,');
  await q1.getByRole('button', { name: 'Check' }).click();
  await expect(q1.locator('.question-message')).toContainText('Write a vector such as');
  await expect(q1.locator('input')).toHaveAttribute('aria-invalid', 'true');
  await expect(q1.locator('input')).toHaveValue('(0, 1,');
  await expect(q1.locator('.question-status')).toHaveText('');
  await expect(q1.getByRole('button', { name: 'Reveal' })).toBeDisabled();
  await q1.locator('input').fill('');
  await q1.getByRole('button', { name: 'Check' }).click();
  await expect(q1.locator('.question-message')).toContainText('empty');
  // A known mistake, named: j turned by α instead of 2α.
  const notDoubled = w.mistakes.find((m) => m.id === 'turn-not-doubled')!;
  await q1.locator('input').fill(typed(notDoubled.value, 'vector', 3));
  await q1.getByRole('button', { name: 'Check' }).click();
  await expect(q1.locator('.question-feedback')).toContainText(`✗ ${notDoubled.feedback}`);
  await expect(q1.locator('.question-status')).toHaveText('1 try so far, not yet right.');
  await expect(rv.locator('.view-concealed')).toBeVisible();
  // Reveal: the picture comes back, the angle turns into place, and the prediction is compared in words.
  await q1.getByRole('button', { name: 'Reveal' }).click();
  await expect(rv.locator('.view-concealed')).toBeHidden();
  await expect(rv.locator('.demo-panes')).toBeVisible();
  await expect(q1.locator('.question-feedback')).toContainText(`Your prediction: w = ${typed(notDoubled.value, 'vector', 3)}. The demo: w = (`);
  await expect(q1.locator('.question-feedback')).toContainText('✗ Your prediction was not right.');
  await expect(q1.locator('.question-solution')).toBeVisible();
  await expect(rv.locator('.demo-summary')).not.toHaveText('The result is hidden until you answer the question below.');
  const angle = jAboutI.variant.params.angle as number;
  await expect.poll(() => rv.getByRole('textbox', { name: "Angle θ (α in the paper's encoding) in degrees" }).inputValue()).toBe(String(angle));

  // ---- a second prediction, by choice (double-cover: what −q does to the object)
  const minusQ = variantOf('s4-minus-q');
  const q2 = card(page, 's4-minus-q');
  await open(page, 's4-minus-q');
  await q2.getByRole('button', { name: 'Set the demo for this question' }).click();
  await expect(page.locator('#demo-double-cover .view-concealed')).toBeVisible();
  if (minusQ.variant.answer.type !== 'choice') throw new Error('s4-minus-q is a choice');
  const right = minusQ.variant.answer.choices.find((c) => c.correct)!;
  await q2.locator(`input[value="${right.id}"]`).check();
  await q2.getByRole('button', { name: 'Check' }).click();
  await expect(q2.locator('.question-feedback')).toContainText('✓');
  await expect(q2.locator('.question-feedback')).toContainText('Press Reveal');
  await q2.getByRole('button', { name: 'Reveal' }).click();
  await expect(page.locator('#demo-double-cover .view-concealed')).toBeHidden();
  await expect(q2.locator('.question-feedback')).toContainText('✓ Your prediction was right.');
  await expect(q2.locator(`label[for$="-${right.id}"] .question-choice-mark`)).toHaveText(' — right');

  // ---- a computation: the product in the other order (the cross product's sign), named; then the right one
  const product = variantOf('s2-product-eq6');
  const q3 = card(page, 's2-product-eq6');
  await open(page, 's2-product-eq6');
  const field = product.fields[0]!;
  const otherOrder = field.mistakes.find((m) => m.id === 'cross-sign')!;
  await q3.locator('input').fill(typed(otherOrder.value, 'quaternion', 3));
  await q3.locator('input').press('Enter');
  await expect(q3.locator('.question-feedback')).toContainText(`✗ ${otherOrder.feedback}`);
  await expect(page.locator('#demo-hamilton-product .readout-concealed').first()).toBeVisible();
  await expect(page.locator('#demo-hamilton-product .hp-panel')).toBeHidden();
  await expect(page.locator('#demo-hamilton-product .demo-concealed-note')).toBeVisible();
  await q3.locator('input').fill(typed(field.expected, 'quaternion', 3));
  await q3.getByRole('button', { name: 'Check' }).click();
  await expect(q3.locator('.question-feedback')).toContainText('✓');
  await expect(q3.locator('.question-status')).toHaveText('Answered: right after 2 tries.');
  await expect(q3.locator('.question-solution')).toBeVisible();
  await expect(page.locator('#demo-hamilton-product .readout-concealed')).toHaveCount(0);
  // Every rule on what this test changed (the question blocks near the screen and the demos they set), the rest of
  // the article's markup being checked with every rule in budgets.spec.ts; and, on the whole page before every demo
  // is mounted, the rule that found two wide equations of §6 without a tab stop on the first load.
  await axe(page, 'the article with questions answered and unanswered', {
    include: ['section.questions[data-mount-started]', '#demo-rotate-vector', '#demo-double-cover', '#demo-hamilton-product'],
    wholePage: ['scrollable-region-focusable'],
  });

  // ---- progress: kept across a reload (in the card and in the contents), then forgotten
  await page.reload();
  await open(page, 's2-product-eq6');
  await expect(q3.locator('.question-status')).toHaveText('Answered: right after 2 tries.');
  await expect(q3.locator('input')).toHaveValue(typed(field.expected, 'quaternion', 3));
  const progress = page.locator('.toc-progress-line');
  await expect(progress).toContainText('2 of 30 questions answered right');
  const reset = page.getByRole('button', { name: 'Forget my answers' });
  await reset.click();
  await expect(progress).toContainText('2 of 30');
  await page.getByRole('button', { name: 'Press again to forget them all' }).click();
  await expect(progress).toContainText('0 of 30');
  await expect(q3.locator('.question-status')).toHaveText('');
  await expect(q3.locator('input')).toHaveValue('');

  // ---- a phone: every question laid out without sideways scrolling
  await page.setViewportSize({ width: 360, height: 780 });
  await open(page, 's2-product-eq6');
  const overflow = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.question')].filter((q) => q.getBoundingClientRect().right > innerWidth + 0.5 || q.scrollWidth > q.clientWidth + 1).map((q) => q.dataset.question),
  );
  expect(overflow).toEqual([]);
});

interface Message {
  type: string;
  id?: number;
  question?: string;
  correct?: boolean;
  attempts?: number;
  answer?: unknown;
  seed?: number;
  questions?: Record<string, { attempts: number; correct: boolean; answered: boolean; seed: number }>;
}

/** A course page of the test's own on the site's origin, with one question's frame, recording the frame's messages. */
async function courseWith(page: Page, src: string): Promise<void> {
  await page.route('**/__question-host.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: `<!doctype html><html lang="en"><title>Course</title><body><iframe id="q" title="question" src="${src}" width="900" height="900"></iframe></body></html>` }),
  );
  await page.addInitScript(() => {
    const w = window as unknown as { __messages: unknown[] };
    w.__messages = [];
    window.addEventListener('message', (e) => w.__messages.push(e.data));
  });
  await page.goto('__question-host.html');
}

const received = (page: Page): Promise<Message[]> => page.evaluate(() => (window as unknown as { __messages: Message[] }).__messages.filter((m) => typeof m?.type === 'string'));

test('embedded in a course page: ready names the question, each checked answer is posted, get returns its state; a set-demo question read from the demo', async ({ page }) => {
  const why = variantOf('s3-why-pure');
  if (why.variant.answer.type !== 'choice') throw new Error('s3-why-pure is a choice');
  const wrong = why.variant.answer.choices.find((c) => !c.correct)!;
  const right = why.variant.answer.choices.find((c) => c.correct)!;
  // What another page left in storage, malformed, is read as no answer at all.
  await page.addInitScript(() => {
    if (location.pathname.endsWith('embed.html')) localStorage.setItem('quaternion-explainer:answers:v1', '{"s3-why-pure":{"7":{"attempts":"many","correct":1}},"__proto__":{"x":{}}}');
  });
  await courseWith(page, `embed.html?question=s3-why-pure&seed=${SEED}`);
  const frame = page.frame({ url: /question=s3-why-pure/ })!;
  await expect(frame.locator('[data-question="s3-why-pure"] .question-status')).toHaveText('');
  await expect.poll(async () => (await received(page)).find((m) => m.type === 'quaternion-explainer:ready')?.question).toBe('s3-why-pure');
  const q = frame.locator('[data-question="s3-why-pure"]');
  await q.locator(`input[value="${wrong.id}"]`).check();
  await q.getByRole('button', { name: 'Check' }).click();
  await expect(q.locator('.question-feedback')).toContainText(`✗ ${wrong.explanation}`);
  await q.locator(`input[value="${right.id}"]`).check();
  await q.getByRole('button', { name: 'Check' }).click();
  await expect.poll(async () => (await received(page)).filter((m) => m.type === 'quaternion-explainer:answer').length).toBe(2);
  const answers = (await received(page)).filter((m) => m.type === 'quaternion-explainer:answer');
  expect(answers.map(({ question, correct, attempts, answer, seed }) => ({ question, correct, attempts, answer, seed }))).toEqual([
    { question: 's3-why-pure', correct: false, attempts: 1, answer: wrong.id, seed: SEED },
    { question: 's3-why-pure', correct: true, attempts: 2, answer: right.id, seed: SEED },
  ]);
  await page.evaluate(() => (document.getElementById('q') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'quaternion-explainer:get', id: 9 }, '*'));
  await expect.poll(async () => (await received(page)).find((m) => m.id === 9)?.questions?.['s3-why-pure']).toEqual({ seed: SEED, attempts: 2, correct: true, answered: true });

  // A set-demo question: the course page sets the demo through the API, and Check reads the demo's own numbers.
  const fullTurn = variantOf('s4-full-turn');
  if (fullTurn.variant.answer.type !== 'demo') throw new Error('s4-full-turn sets the demo');
  const { right: rightParams, wrong: wrongSettings } = fullTurn.variant.answer.task.examples;
  await page.evaluate((src) => ((document.getElementById('q') as HTMLIFrameElement).src = src), `embed.html?question=s4-full-turn&seed=${SEED}`);
  const demoFrame = page.frameLocator('#q');
  await expect(demoFrame.locator('[data-question="s4-full-turn"]').getByRole('button', { name: 'Check' })).toBeVisible();
  const setAndCheck = async (params: Record<string, unknown>, id: number): Promise<string> => {
    await page.evaluate(([p, i]) => (document.getElementById('q') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'quaternion-explainer:set', id: i, params: p }, '*'), [params, id] as const);
    await expect.poll(async () => (await received(page)).some((m) => m.id === id)).toBe(true);
    await demoFrame.locator('[data-question="s4-full-turn"]').getByRole('button', { name: 'Check' }).click();
    return (await demoFrame.locator('[data-question="s4-full-turn"] .question-feedback').textContent()) ?? '';
  };
  expect(await setAndCheck(wrongSettings[0]!.params, 21)).toMatch(/^✗/);
  expect(await setAndCheck(rightParams, 22)).toMatch(/^✓/);
});

test('with storage blocked, as in a sandboxed or private frame: the question works and says nothing will be kept', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(window, 'localStorage', {
      get() {
        throw new DOMException('blocked', 'SecurityError');
      },
    });
  });
  await page.goto(`embed.html?question=s2-inverse&seed=${SEED}`);
  const inverse = variantOf('s2-inverse');
  const q = card(page, 's2-inverse');
  await expect(page.locator('.question-not-kept')).toContainText('will not be kept');
  await q.locator('input').fill(typed(inverse.fields[0]!.expected, 'quaternion', 3));
  await q.getByRole('button', { name: 'Check' }).click();
  await expect(q.locator('.question-feedback')).toContainText('✓');
  await expect(page.locator('.questions-seed')).toContainText(`seed ${SEED}`);
  // A prediction alone in a frame: the demo is set at once, and its table and presets (which would give the answer)
  // are hidden, whatever the table's own display rule.
  await page.goto(`embed.html?question=s2-unit-product&seed=${SEED}`);
  await expect(page.locator('.demo-concealed-note')).toBeVisible();
  await expect(page.locator('.ijk-panel')).toBeHidden();
  await expect(page.getByRole('button', { name: 'ki = j' })).toBeHidden();
  await page.goto('embed.html?question=no-such-question');
  await expect(page.locator('.notice-warn')).toContainText('There is no question called “no-such-question”');
  await page.goto('embed.html?question=s2-inverse&seed=abc');
  await expect(page.locator('.notice-warn').first()).toContainText('seed “abc” is not a whole number');
});
