#!/usr/bin/env node
// A plain static file server for the built site (dist/), on 127.0.0.1 only.
// Usage: node scripts/serve.mjs [--dir dist] [--port 4173] [--prefix /courses/math101/quaternions/] [--csp]
//   --prefix serves the site under a sub-folder, as a course site would;
//   --csp adds the Content-Security-Policy header the README documents.
// Text (HTML, scripts, styles) is sent gzip-compressed to a browser that accepts it, as any static
// host does: the article's HTML is 1.58 MB, 84 KB compressed.
import { createServer } from 'node:http';
import { createReadStream, readFileSync, statSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { gzipSync } from 'node:zlib';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const root = resolve(opt('dir', 'dist'));
const prefix = ('/' + opt('prefix', '/').replace(/^\/+|\/+$/g, '') + '/').replace(/\/+/g, '/');
const wantedPort = Number(opt('port', process.env.PORT ?? '4173'));
const csp = args.includes('--csp');

// The policy the README and the instructors' page document: no inline script or style at all;
// img-src data:/blob: for the favicon stub and a picture the reader opens in the colour demo.
const CSP =
  "default-src 'self'; script-src 'self'; object-src 'none'; base-uri 'none'; " +
  "style-src 'self'; img-src 'self' data: blob:";

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.webp': 'image/webp',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};

const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.svg', '.txt']);
/** Compressed bodies, by path, kept while the file's size and time are unchanged. */
const gzipped = new Map();
function gzipOf(file) {
  const key = `${file.size}:${file.mtimeMs}`;
  const hit = gzipped.get(file.full);
  if (hit && hit.key === key) return hit.body;
  const body = gzipSync(readFileSync(file.full), { level: 9 });
  gzipped.set(file.full, { key, body });
  return body;
}

function fileFor(urlPath) {
  if (!urlPath.startsWith(prefix)) return null;
  let rel = decodeURIComponent(urlPath.slice(prefix.length));
  if (rel === '' || rel.endsWith('/')) rel += 'index.html';
  const full = normalize(join(root, rel));
  if (full !== root && !full.startsWith(root + sep)) return null;
  try {
    const st = statSync(full);
    if (st.isDirectory()) return fileFor(urlPath.replace(/\/?$/, '/'));
    return { full, size: st.size, mtimeMs: st.mtimeMs };
  } catch {
    return null;
  }
}

const server = createServer((req, res) => {
  let path;
  try {
    path = new URL(req.url ?? '/', 'http://x').pathname;
  } catch {
    path = '/';
  }
  if (path === prefix.slice(0, -1)) {
    res.writeHead(301, { Location: prefix });
    res.end();
    return;
  }
  let file;
  try {
    file = fileFor(path);
  } catch {
    file = null;
  }
  const headers = { 'X-Content-Type-Options': 'nosniff', 'Cache-Control': 'no-cache' };
  if (csp) headers['Content-Security-Policy'] = CSP;
  if (!file) {
    res.writeHead(404, { ...headers, 'Content-Type': 'text/plain; charset=utf-8' });
    res.end('Not found\n');
    return;
  }
  const ext = extname(file.full).toLowerCase();
  const type = TYPES[ext] ?? 'application/octet-stream';
  if (COMPRESSIBLE.has(ext) && /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''))) {
    const body = gzipOf(file);
    res.writeHead(200, { ...headers, 'Content-Type': type, 'Content-Encoding': 'gzip', 'Content-Length': body.length, Vary: 'Accept-Encoding' });
    res.end(req.method === 'HEAD' ? undefined : body);
    return;
  }
  res.writeHead(200, { ...headers, 'Content-Type': type, 'Content-Length': file.size, ...(COMPRESSIBLE.has(ext) ? { Vary: 'Accept-Encoding' } : {}) });
  if (req.method === 'HEAD') res.end();
  else createReadStream(file.full).pipe(res);
});

function listen(port, triesLeft) {
  server.once('error', (err) => {
    if (err.code === 'EADDRINUSE' && triesLeft > 0 && !process.env.PORT) listen(port + 1, triesLeft - 1);
    else {
      console.error(`serve: cannot listen on 127.0.0.1:${port}: ${err.message}`);
      process.exit(1);
    }
  });
  server.listen(port, '127.0.0.1', () => {
    console.log(`Serving ${root} at http://127.0.0.1:${port}${prefix}${csp ? ' (with Content-Security-Policy)' : ''}`);
    console.log('Press Ctrl+C to stop.');
  });
}
listen(wantedPort, 20);
