// A small W3C WebDriver client (HTTP and JSON, no dependency) for the engine that speaks only that:
// WebKitGTK's WebKitWebDriver, which has no BiDi. It knows the few commands the smoke suite needs.

/** A WebDriver error, with the command that met it. */
export class WebDriverError extends Error {}

export class WebDriverSession {
  private constructor(
    private readonly base: string,
    private readonly id: string,
    /** The browser's version, as the driver says it. */
    readonly browserVersion: string,
  ) {}

  /** Opens a session on the driver at `base` (http://127.0.0.1:<port>) with these capabilities. */
  static async start(base: string, alwaysMatch: Record<string, unknown>): Promise<WebDriverSession> {
    const value = (await call(base, 'POST', '/session', { capabilities: { alwaysMatch } })) as { sessionId: string; capabilities: { browserVersion?: string } };
    return new WebDriverSession(base, value.sessionId, value.capabilities.browserVersion ?? 'unknown');
  }

  private command(method: string, path: string, body?: unknown): Promise<unknown> {
    return call(this.base, method, `/session/${this.id}${path}`, body);
  }

  /** Navigates and waits for the page's load event (the default page-load strategy). */
  async navigate(url: string): Promise<void> {
    await this.command('POST', '/url', { url });
  }

  async setWindowSize(width: number, height: number): Promise<void> {
    await this.command('POST', '/window/rect', { width, height });
  }

  /** Runs a script's body in the page (its arguments are `arguments`); a promise it returns is awaited. */
  execute(script: string, args: readonly unknown[] = []): Promise<unknown> {
    return this.command('POST', '/execute/sync', { script, args });
  }

  /** The window's visible part, as a PNG. */
  async screenshot(): Promise<Buffer> {
    return Buffer.from((await this.command('GET', '/screenshot')) as string, 'base64');
  }

  /** Types keys (WebDriver's key codes for the special ones) into the element the CSS selector finds first. */
  async sendKeys(selector: string, text: string): Promise<void> {
    const found = (await this.command('POST', '/element', { using: 'css selector', value: selector })) as Record<string, string>;
    const element = Object.values(found)[0]!;
    await this.command('POST', `/element/${element}/value`, { text });
  }

  async quit(): Promise<void> {
    await this.command('DELETE', '');
  }
}

/** One command: its JSON `value`, or a WebDriverError with the driver's message. */
async function call(base: string, method: string, path: string, body?: unknown): Promise<unknown> {
  const response = await fetch(base + path, {
    method,
    headers: body === undefined ? {} : { 'content-type': 'application/json; charset=utf-8' },
    body: body === undefined ? null : JSON.stringify(body),
  });
  const json = (await response.json()) as { value: unknown };
  if (!response.ok) {
    const v = json.value as { error?: string; message?: string };
    throw new WebDriverError(`${method} ${path}: ${v.error ?? response.status} ${v.message ?? ''}`.trim());
  }
  return json.value;
}

/** Waits until a driver answers its /status as ready (it was just started), at most `ms`. */
export async function waitForDriver(base: string, ms: number): Promise<void> {
  const deadline = Date.now() + ms;
  for (;;) {
    try {
      const status = (await call(base, 'GET', '/status')) as { ready?: boolean };
      if (status.ready) return;
    } catch (e) {
      if (Date.now() > deadline) throw new WebDriverError(`no WebDriver at ${base} after ${ms} ms: ${String(e)}`);
    }
    if (Date.now() > deadline) throw new WebDriverError(`the WebDriver at ${base} was not ready after ${ms} ms`);
    await new Promise((r) => setTimeout(r, 100));
  }
}
