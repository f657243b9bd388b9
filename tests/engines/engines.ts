// The two engines of the smoke suite behind one small interface: Firefox through puppeteer-core over
// WebDriver BiDi (no geckodriver), WebKitGTK's MiniBrowser through its WebKitWebDriver (plain WebDriver:
// webdriver.ts). Both need an X display (display.ts): Firefox's WebGL does even headless, else the
// site's no-WebGL notice shows; MiniBrowser has no headless mode.
import { spawn, type ChildProcess } from 'node:child_process';
import puppeteer from 'puppeteer-core';
import { findEngines } from '../../scripts/browser.mjs';
import type { Shot } from '../e2e/fixtures/pixels.ts';
import { decodePng } from '../e2e/fixtures/png.ts';
import { waitForDriver, WebDriverSession } from './webdriver.ts';

export type EngineName = 'firefox' | 'webkit';

/** One browser window, driven the same way whichever engine it is. */
export interface Engine {
  readonly name: EngineName;
  readonly version: string;
  /** Loads `url` as a new document (also when only its #hash differs) and waits for its load event. */
  open(url: string): Promise<void>;
  /** Runs `fn` in the page with JSON arguments and gives its result (a promise awaited), as JSON. */
  run<A extends unknown[], R>(fn: (...args: A) => R, ...args: A): Promise<Awaited<R>>;
  /**
   * A picture of the window's content area, decoded (one pixel a CSS pixel), holding at least `box`: Firefox takes
   * that part only, WebKit the whole window (its pictures of an element show WebGL black).
   */
  screenshot(box: Box): Promise<Shot>;
  /** Presses a key in the element `selector` finds, as a reader would (the focus moves there first). */
  press(selector: string, key: Key): Promise<void>;
  close(): Promise<void>;
}

export const VIEWPORT = { width: 1280, height: 900 };

/** The keys the suite presses, and their codes in WebDriver's keyboard. */
const WEBDRIVER_KEYS = { ArrowRight: '\uE014' } as const;
export type Key = keyof typeof WEBDRIVER_KEYS;

/** A rectangle of the window, in CSS pixels from its top left. */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Why this engine cannot run here (a missing program, with the package that brings it), or null. */
export function engineProblem(name: EngineName, display: string | undefined): string | null {
  const found = findEngines();
  const lacks: string[] = [];
  if (name === 'firefox' && !found.firefox) lacks.push('Firefox (Debian: firefox-esr; or set FIREFOX_PATH)');
  if (name === 'webkit' && !found.webkitDriver) lacks.push('WebKitWebDriver (Debian: webkit2gtk-driver)');
  if (name === 'webkit' && !found.miniBrowser) lacks.push("WebKitGTK's MiniBrowser (Debian: libwebkit2gtk-4.1-0, which webkit2gtk-driver brings)");
  if (!display) lacks.push(`an X display: no Xvfb (Debian: xvfb) and no DISPLAY (${name === 'firefox' ? "Firefox's WebGL needs one even headless" : 'MiniBrowser has no headless mode'})`);
  return lacks.length ? `${name} skipped: no ${lacks.join(', no ')}.` : null;
}

/** Starts the engine on X display `display`; `driverPort` is free for WebKitWebDriver. */
export function launchEngine(name: EngineName, display: string, driverPort: number): Promise<Engine> {
  return name === 'firefox' ? launchFirefox(display) : launchWebKit(display, driverPort);
}

/** A hash-only change of address is not a new document: go through a blank page first. */
function needsBlankFirst(url: string): boolean {
  return url.includes('#');
}

async function launchFirefox(display: string): Promise<Engine> {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: findEngines().firefox!,
    headless: true,
    env: { ...process.env, DISPLAY: display },
  });
  const page = await browser.newPage();
  await page.setViewport(VIEWPORT);
  return {
    name: 'firefox',
    version: await browser.version(),
    async open(url) {
      if (needsBlankFirst(url)) await page.goto('about:blank');
      await page.goto(url, { waitUntil: 'load' });
    },
    run: (fn, ...args) => page.evaluate(fn as (...a: unknown[]) => unknown, ...args) as never,
    async screenshot(box) {
      const x = Math.max(0, Math.floor(box.x));
      const y = Math.max(0, Math.floor(box.y));
      const width = Math.min(VIEWPORT.width, Math.ceil(box.x + box.width)) - x;
      const height = Math.min(VIEWPORT.height, Math.ceil(box.y + box.height)) - y;
      // Puppeteer's clip is in the document's coordinates, the box in the window's.
      const [left, top] = await page.evaluate(() => [scrollX, scrollY]);
      const png = await page.screenshot({ type: 'png', clip: { x: x + left!, y: y + top!, width, height } });
      return { img: decodePng(Buffer.from(png)), ox: x, oy: y };
    },
    async press(selector, key) {
      await page.focus(selector);
      await page.keyboard.press(key);
    },
    close: () => browser.close(),
  };
}

/** WebKitWebDriver on `port`, with MiniBrowser on `display`; stopped with the session. */
async function launchWebKit(display: string, port: number): Promise<Engine> {
  const found = findEngines();
  const driver: ChildProcess = spawn(found.webkitDriver!, [`--port=${port}`], { env: { ...process.env, DISPLAY: display }, stdio: 'ignore' });
  // Not left behind by a worker that ends early (a test past its time): it would hold the port.
  process.once('exit', () => driver.kill());
  const base = `http://127.0.0.1:${port}`;
  let session: WebDriverSession;
  try {
    await waitForDriver(base, 10_000);
    session = await WebDriverSession.start(base, {
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: found.miniBrowser!, args: ['--automation'] },
    });
  } catch (e) {
    driver.kill();
    throw e;
  }
  const run = <A extends unknown[], R>(fn: (...args: A) => R, ...args: A) =>
    session.execute(`return (${fn.toString()}).apply(null, arguments);`, args) as Promise<Awaited<R>>;
  await sizeContentArea(session, run);
  return {
    name: 'webkit',
    version: `WebKitGTK ${session.browserVersion} (MiniBrowser)`,
    async open(url) {
      if (needsBlankFirst(url)) await session.navigate('about:blank');
      await session.navigate(url);
    },
    run,
    screenshot: async () => ({ img: decodePng(await session.screenshot()), ox: 0, oy: 0 }),
    press: (selector, key) => session.sendKeys(selector, WEBDRIVER_KEYS[key]),
    async close() {
      await session.quit().catch(() => undefined);
      driver.kill();
    },
  };
}

/** Sizes MiniBrowser's window so that its content area (the window less its toolbar) is VIEWPORT. */
async function sizeContentArea(session: WebDriverSession, run: Engine['run']): Promise<void> {
  const { width, height } = VIEWPORT;
  await session.setWindowSize(width, height);
  const inner = await run(() => [innerWidth, innerHeight]);
  await session.setWindowSize(2 * width - inner[0]!, 2 * height - inner[1]!);
}
