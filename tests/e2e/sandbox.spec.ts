// The embed page in a frame sandboxed as many LMSs sandbox every frame (sandbox="allow-scripts": an opaque origin),
// from a plain static server that sends no CORS headers, on a course page of another origin: the frame loads the
// classic sandboxed bundle (src/pages/embed-boot.ts), draws its demo where three.js puts w's tip, says ready and
// answers a set, all without a console error or a failed request; the same page in an ordinary frame beside it
// still loads the module entry and never the sandboxed bundle. One page load.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';
import type { Frame, Page, Request } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, DIST, expect, hexToRgb, MESSAGE_LOG_SCRIPT, projectInTest, test, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const KEY = 'rotate-vector/main';
const PREFIX = 'quaternion-explainer:';
const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.woff2': 'font/woff2', '.txt': 'text/plain', '.json': 'application/json' };

/**
 * The built site as a plain static host serves it: a file and its type, nothing more (no Access-Control-Allow-Origin);
 * and at /course.html a course page with the two frames, whose own origin differs from the site's by its host name.
 */
function staticServer(coursePage: (site: string) => string): Promise<{ server: Server; site: string; course: string }> {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    if (path === `${sep}course.html`) return void res.writeHead(200, { 'Content-Type': 'text/html' }).end(coursePage(site));
    readFile(join(DIST, path)).then(
      (body) => res.writeHead(200, { 'Content-Type': TYPES[extname(path)] ?? 'application/octet-stream' }).end(body),
      () => res.writeHead(404).end(),
    );
  });
  let site = '';
  return new Promise((resolve) =>
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      site = `http://127.0.0.1:${port}`;
      resolve({ server, site, course: `http://localhost:${port}/course.html` });
    }),
  );
}

const FRAMES = { sandboxed: 'demo=rotate-vector&angle=30', plain: 'demo=rotate-vector&angle=60' };

/** The course page: the sandboxed frame on top (in view, borderless, so that its box is its viewport), the plain one below. */
function coursePage(site: string): string {
  const frames = Object.entries(FRAMES)
    .map(([id, query]) => `<iframe id="${id}" title="${id}" ${id === 'sandboxed' ? 'sandbox="allow-scripts" ' : ''}src="${site}/embed.html?${query}" width="720" height="560" style="border: 0; display: block"></iframe>`)
    .join('');
  return `<!doctype html><html lang="en"><title>Course</title><script>${MESSAGE_LOG_SCRIPT}</script><body style="margin: 0">${frames}</body></html>`;
}

interface Received {
  frame: string;
  origin: string;
  type: string;
  id?: unknown;
  params?: Record<string, unknown>;
}

const received = (page: Page, frame: string, type: string): Promise<Received[]> =>
  page.evaluate(([f, t]) => (window as unknown as { __messages: Received[] }).__messages.filter((m) => m.frame === f && m.type === t), [frame, PREFIX + type]);

/** A point on w's head (a little back from the tip) for v = j turned by `deg` about i, with three.js. */
function headOfW(deg: number): Vector3 {
  const w = new Vector3(0, 1, 0).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), (deg * Math.PI) / 180));
  return w.multiplyScalar(1 - 0.09 / w.length());
}

/** Orange pixels of w's head around where it is for `deg`, on the page's screen (the frame sits at the page's top left). */
async function tipHits(page: Page, frame: Frame, deg: number): Promise<number> {
  // projectInTest asks the page for its camera through evaluate() alone, which the frame answers the same way.
  const at = await projectInTest(frame as unknown as Page, KEY, headOfW(deg));
  return countOnScreen(page, at, ORANGE, 1, 45);
}

test('a sandbox="allow-scripts" frame from a server without CORS headers draws, says ready and answers set; a plain frame keeps the modules', async ({ page }) => {
  const { server, site, course } = await staticServer(coursePage);
  try {
    // The server sends no CORS header, even to a request from an opaque origin: otherwise this would pass for the wrong reason.
    const probe = await fetch(`${site}/embed.html`, { headers: { Origin: 'null' } });
    expect(probe.headers.get('access-control-allow-origin')).toBeNull();

    const requests: Record<keyof typeof FRAMES, string[]> = { sandboxed: [], plain: [] };
    const failed: string[] = [];
    const frameOf = (r: Request): keyof typeof FRAMES | null => {
      const url = r.frame().url();
      return url.includes(FRAMES.sandboxed) ? 'sandboxed' : url.includes(FRAMES.plain) ? 'plain' : null;
    };
    page.on('request', (r) => {
      const from = frameOf(r);
      if (from) requests[from].push(new URL(r.url()).pathname.replace(/^.*\//, ''));
    });
    page.on('requestfailed', (r) => void failed.push(`${r.url()}: ${r.failure()?.errorText}`));
    await page.goto(course);

    await expect.poll(async () => (await received(page, 'sandboxed', 'ready')).length, 'ready from the sandboxed frame').toBe(1);
    const [ready] = await received(page, 'sandboxed', 'ready');
    // The frame's origin is opaque: it writes from "null", and only a message to '*' reaches it.
    expect(ready!.origin).toBe('null');
    expect(ready!.params).toMatchObject({ angle: 30 });
    const frame = page.frame({ url: (u) => u.search.includes(FRAMES.sandboxed) })!;
    expect(await frame.evaluate(() => window.origin)).toBe('null');

    await waitForPane(frame as unknown as Page, KEY);
    expect(await tipHits(page, frame, 30), "w's head drawn at 30°").toBeGreaterThanOrEqual(5);

    await page.evaluate((type) => (document.getElementById('sandboxed') as HTMLIFrameElement).contentWindow!.postMessage({ type, id: 7, params: { angle: 120 } }, '*'), `${PREFIX}set`);
    await expect.poll(async () => (await received(page, 'sandboxed', 'state')).find((m) => m.id === 7)?.params?.angle, 'the reply to set').toBe(120);
    await expect.poll(() => tipHits(page, frame, 120), "w's head drawn at 120° after set").toBeGreaterThanOrEqual(5);
    expect(await tipHits(page, frame, 30), "w's head gone from 30°").toBeLessThan(3);

    // The plain frame, meanwhile, loaded the page as before: the module entry and its modules, not the sandboxed bundle.
    await expect.poll(async () => (await received(page, 'plain', 'ready')).length, 'ready from the plain frame').toBe(1);
    const bundle = /^embed-sandboxed-/;
    expect(requests.sandboxed.filter((f) => bundle.test(f)).map((f) => extname(f)).sort(), 'the sandboxed bundle, stylesheet and script').toEqual(['.css', '.js']);
    expect(requests.sandboxed.filter((f) => f.endsWith('.js') && !/^embed-(boot|sandboxed)-/.test(f)), 'no module in the sandboxed frame').toEqual([]);
    expect(requests.plain.filter((f) => bundle.test(f)), 'no sandboxed bundle in the plain frame').toEqual([]);
    expect(requests.plain.filter((f) => /^(embed-boot|embed|core|mount|three|views-operator|demos-operator)-[\w-]+\.js$/.test(f)).length, 'the plain frame’s modules').toBeGreaterThanOrEqual(7);
    expect(failed, 'failed requests').toEqual([]);
  } finally {
    server.close();
  }
});
