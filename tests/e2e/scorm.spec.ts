// The SCORM 1.2 package (issue 21, point 7; `npm run build:scorm` wrote it): unpacked by the tests' own zip reader,
// its manifest's launch file served inside an LMS's player page, routed on a made-up origin as an LMS serves a
// package, whose window has a stand-in SCORM 1.2 API recording every call. The reader answers one question right in
// the article: the session starts, the score and the status go to the LMS and are committed, and closing the
// activity ends the session. Then the same launch file in a course page of another origin with no API at all (the
// search for it meets a window it may not read): nothing is called, nothing thrown, no console error (the fixture).
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, FrameLocator } from '@playwright/test';
import { findQuestion } from '../../src/questions/index.ts';
import { unzip } from '../unit/scorm-unzip.ts';
import { expect, test } from './fixtures/index.ts';

const PACKAGE = resolve(process.env.E2E_SCORM ?? 'dist-scorm', 'quaternions-scorm12.zip');
const LMS = 'http://lms.test';
const COURSE = 'http://course.test';
const QUESTION = 's1-not-euler-angles';

/** The package's files by name, the launch file its manifest names, and the article's count of questions. */
function unpack(): { files: Map<string, Buffer>; launch: string; total: number } {
  expect(existsSync(PACKAGE), 'npm run build:scorm first').toBe(true);
  const files = new Map(unzip(readFileSync(PACKAGE)).map((e) => [e.name, e.data]));
  const manifest = files.get('imsmanifest.xml')?.toString('utf8') ?? '';
  expect(manifest).toContain('<schemaversion>1.2</schemaversion>');
  const launch = /<resource\b[^>]*adlcp:scormtype="sco"[^>]*\bhref="([^"]+)"/.exec(manifest)?.[1] ?? '';
  expect(files.has(launch), `the launch file ${launch} is in the package`).toBe(true);
  const html = files.get(launch)!.toString('utf8');
  expect(html).toContain('<title>Quaternions as rotations — an interactive explainer</title>');
  const ids = [...html.matchAll(/<section class="questions"[^>]*\bdata-questions="([^"]*)"/g)].flatMap((m) => m[1]!.split(' '));
  expect(ids).toContain(QUESTION);
  return { files, launch, total: ids.length };
}

/** The LMS's player: the activity in a frame, under a window that holds SCORM 1.2's eight functions, each recording its call. */
const PLAYER = (src: string): string => `<!doctype html><html lang="en"><title>LMS player</title>
<script>
  window.calls = [];
  const values = { 'cmi.core.lesson_status': 'not attempted', 'cmi.core.score.raw': '' };
  const record = (name, result) => (...args) => (window.calls.push([name, ...args]), result(...args));
  window.API = {
    LMSInitialize: record('LMSInitialize', () => 'true'),
    LMSFinish: record('LMSFinish', () => 'true'),
    LMSGetValue: record('LMSGetValue', (e) => values[e] ?? ''),
    LMSSetValue: record('LMSSetValue', (e, v) => ((values[e] = v), 'true')),
    LMSCommit: record('LMSCommit', () => 'true'),
    LMSGetLastError: record('LMSGetLastError', () => '0'),
    LMSGetErrorString: record('LMSGetErrorString', () => ''),
    LMSGetDiagnostic: record('LMSGetDiagnostic', () => ''),
  };
</script>
<body><iframe title="activity" src="${src}" width="1260" height="860"></iframe></body></html>`;

const TYPES: Record<string, string> = { html: 'text/html', xml: 'application/xml' };

/** Serves the package under LMS/package/, and `pages` (path → HTML) on their own origins. */
async function serve(context: BrowserContext, files: Map<string, Buffer>, pages: Record<string, string>): Promise<void> {
  await context.route(/^http:\/\/(lms|course)\.test\//, (route) => {
    const url = new URL(route.request().url());
    const page = pages[`${url.origin}${url.pathname}`];
    if (page !== undefined) return route.fulfill({ contentType: 'text/html', body: page });
    const file = url.origin === LMS && url.pathname.startsWith('/package/') ? files.get(url.pathname.slice('/package/'.length)) : undefined;
    if (!file) return route.fulfill({ status: 404, body: '' });
    return route.fulfill({ contentType: TYPES[url.pathname.split('.').pop()!] ?? 'application/octet-stream', body: file });
  });
}

/** The contents' line of the reader's count, once the article's script has run. */
async function progressShown(frame: FrameLocator, right: number, total: number): Promise<void> {
  await expect(frame.locator('.toc-progress-line')).toHaveText(new RegExp(`^${right} of ${total} questions answered right`));
}

test('in an LMS: the session starts, a right answer sends the score and the status, committed; leaving ends it', async ({ page }) => {
  const { files, launch, total } = unpack();
  await serve(page.context(), files, { [`${LMS}/player.html`]: PLAYER(`package/${launch}`) });
  await page.goto(`${LMS}/player.html`);
  const frame = page.frameLocator('iframe');
  await progressShown(frame, 0, total);
  const calls = (): Promise<string[][]> => page.evaluate(() => (window as unknown as { calls: string[][] }).calls);
  const sets = async (): Promise<string[]> => (await calls()).filter((c) => c[0] === 'LMSSetValue').map((c) => `${c[1]}=${c[2]}`);
  await expect.poll(async () => (await calls())[0]).toEqual(['LMSInitialize', '']);
  await expect.poll(sets).toEqual(['cmi.core.score.raw=0', 'cmi.core.score.min=0', 'cmi.core.score.max=100', 'cmi.core.lesson_status=incomplete']);

  // One question answered right, in the article.
  const variant = findQuestion(QUESTION)!.variant(1);
  if (variant.answer.type !== 'choice') throw new Error(`${QUESTION} is a choice`);
  const right = variant.answer.choices.find((c) => c.correct)!;
  const card = frame.locator(`[data-question="${QUESTION}"]`);
  await expect
    .poll(async () => {
      await frame.locator(`section.questions[data-questions~="${QUESTION}"]`).scrollIntoViewIfNeeded();
      return card.count();
    })
    .toBe(1);
  await card.locator(`input[value="${right.id}"]`).check();
  await card.getByRole('button', { name: 'Check' }).click();
  await expect(card.locator('.question-feedback')).toContainText('✓');
  await progressShown(frame, 1, total);
  const percent = String(Math.round((10_000 * 1) / total) / 100);
  await expect.poll(async () => (await sets()).slice(4)).toEqual([`cmi.core.score.raw=${percent}`, 'cmi.core.score.min=0', 'cmi.core.score.max=100']);
  // Committed after it was set, and the session still open.
  const names = (await calls()).map((c) => c[0]);
  expect(names.lastIndexOf('LMSCommit')).toBeGreaterThan(names.lastIndexOf('LMSSetValue'));
  expect(names).not.toContain('LMSFinish');

  // The LMS closes the activity: its page goes, and the session ends (time spent, committed, finished).
  await page.locator('iframe').evaluate((f) => f.remove());
  await expect.poll(async () => (await calls()).slice(-3).map((c) => c[0])).toEqual(['LMSSetValue', 'LMSCommit', 'LMSFinish']);
  expect((await calls()).at(-3)).toEqual(['LMSSetValue', 'cmi.core.session_time', expect.stringMatching(/^\d{2,4}:\d\d:\d\d\.\d\d$/)]);
});

test('without an LMS, in a course page of another origin: nothing is called, nothing thrown, no console error', async ({ page }) => {
  const { files, launch, total } = unpack();
  // The course page keeps a stand-in API that the activity, on another origin, cannot reach and must not touch.
  await serve(page.context(), files, { [`${COURSE}/page.html`]: PLAYER(`${LMS}/package/${launch}`) });
  await page.goto(`${COURSE}/page.html`);
  const frame = page.frameLocator('iframe');
  await progressShown(frame, 0, total);
  await expect(frame.locator('h1')).toHaveText('Quaternions as a rotation operator');
  // The article's script has run to its end; give the search's promise a moment more.
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => (window as unknown as { calls: unknown[] }).calls)).toEqual([]);
});
