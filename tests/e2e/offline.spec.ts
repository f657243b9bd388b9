// The complete offline package: the single file, opened from disk, carries the instructors' page (the guide, the
// demos' cards, the questions' list, the outputs tables, the API) and its examples open the same file; the article
// links to that page in the folder build and in the single file alike.
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { axe, DEMO_IDS, expect, SINGLE_FILE, test } from './fixtures/index.ts';

const INSTRUCTORS_LINK = 'For instructors: embedding, the API, offline use';

test("the single file from disk shows the instructors' page from its article's footer, and its examples open the same file", async ({ page }) => {
  expect(existsSync(SINGLE_FILE), 'npm run build:single first').toBe(true);
  const file = pathToFileURL(SINGLE_FILE).href;
  // Everything comes from the file itself: no other file beside it (embed.html), nothing over the network.
  const elsewhere: string[] = [];
  page.on('request', (r) => {
    if (!r.url().startsWith(file) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) elsewhere.push(r.url());
  });
  await page.goto(file);
  await expect(page.locator('h1')).toHaveText('Quaternions as a rotation operator');
  const footerLink = page.locator('.site-footer').getByRole('link', { name: INSTRUCTORS_LINK });
  await expect(footerLink).toHaveAttribute('href', '?page=instructors');
  await footerLink.click();
  await expect(page).toHaveURL(`${file}?page=instructors`);

  await expect(page.locator('h1')).toHaveText('For instructors');
  await expect(page).toHaveTitle('For instructors — Quaternions as rotations');
  // What the folder build's page shows: the guide and the API, every demo's card and outputs, the questions' list.
  await expect(page.getByRole('heading', { name: 'Driving a demo from your page (the API)' })).toBeVisible();
  await expect(page.locator('.catalogue-card')).toHaveCount(DEMO_IDS.length);
  await expect(page.locator('.outputs-demo')).toHaveCount(DEMO_IDS.length);
  await expect(page.locator('#outputs-rotate-vector table th[scope="row"] code').first()).toBeAttached();
  await expect(page.locator('#question-catalogue .question-entry').first()).toBeVisible();
  for (const list of ['#demo-catalogue', '#question-catalogue']) await expect(page.locator(list)).not.toHaveAttribute('aria-busy', 'true');
  // The article's own parts are gone from the page, not only hidden.
  await expect(page.locator('.toc, figure.demo')).toHaveCount(0);

  // A card's example link is this same file, by its name alone (as a code pasted beside it would be).
  const card = page.locator('#catalogue-rotate-vector');
  const example = card.getByRole('link', { name: 'Open alone (embed page)' });
  await expect(example).toHaveAttribute('href', /^quaternions\.html\?demo=rotate-vector&/);
  // The folder build's page is checked whole (instructors-questions.spec.ts), its lists as the same code makes them:
  // here, a part of each kind, in the article's styles, and the rules the page's swap into the article could break.
  await axe(page, "the single file's instructors' page", {
    include: ['.site-header', '#offline', '#catalogue-rotate-vector', '#outputs-rotate-vector', '#questions-s1', '.site-footer'],
    wholePage: ['document-title', 'html-has-lang', 'bypass', 'duplicate-id-aria', 'landmark-one-main', 'landmark-unique', 'page-has-heading-one', 'region'],
  });

  await example.click();
  await expect(page).toHaveURL(new RegExp(`^${file.replace(/[.?*+^$()[\]{}|\\]/g, '\\$&')}\\?demo=rotate-vector&`));
  await expect(page.locator('.demo-summary')).toContainText('rotated');
  expect(elsewhere).toEqual([]);
});

test("the folder build's article links to instructors.html beside it", async ({ request }) => {
  const article = await (await request.get('index.html')).text();
  expect(article).toContain(`<a href="./instructors.html">${INSTRUCTORS_LINK}</a>`);
  expect((await request.get('instructors.html')).status()).toBe(200);
});
