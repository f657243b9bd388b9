// The built site as the smoke suite serves it to the other engines: the files of the build folder as
// they are, except that every HTML page gets the error probe (probe.js) as the first script of its
// <head>. WebKit's WebDriver cannot listen to a page's console, and no script can be put into a page
// before it loads through WebDriver, so the page itself must carry it.
import { readFile } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize, sep } from 'node:path';

export const PROBE_PATH = '/__engines/probe.js';
const PROBE_FILE = new URL('./probe.js', import.meta.url);

const TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.woff2': 'font/woff2',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/** The page with the probe's <script> as the first thing in its <head>. */
export function withProbe(html: string): string {
  return html.replace(/<head>/i, `<head><script src="${PROBE_PATH}"></script>`);
}

/** Serves `root` on 127.0.0.1:`port` until closed. */
export async function serveBuild(root: string, port: number): Promise<Server> {
  const probe = await readFile(PROBE_FILE);
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (path === PROBE_PATH) {
      res.writeHead(200, { 'content-type': TYPES['.js']! }).end(probe);
      return;
    }
    const file = normalize(join(root, path.endsWith('/') ? `${path}index.html` : path));
    if (!file.startsWith(normalize(root) + sep)) {
      res.writeHead(403).end();
      return;
    }
    readFile(file).then(
      (body) => {
        const type = TYPES[extname(file)] ?? 'application/octet-stream';
        res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' });
        res.end(type.startsWith('text/html') ? withProbe(body.toString('utf8')) : body);
      },
      () => res.writeHead(404, { 'content-type': 'text/plain' }).end('not found'),
    );
  });
  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, '127.0.0.1', resolve);
  });
  return server;
}
