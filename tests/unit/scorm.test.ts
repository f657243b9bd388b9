// The SCORM 1.2 package (issue 21, point 7: scripts/build-scorm.mjs, scripts/zip.mjs): the zip read back by a reader
// written apart from the writer (scorm-unzip.ts, with its own CRC-32) and by `unzip -t` where the machine has it; the
// manifest parsed as XML: SCORM 1.2's schema and version, one organisation with one item titled from the page's
// <title>, one SCO resource launching the single file and listing every file of the zip; the script run as npm runs it.
import { execFileSync, spawnSync } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { buildPackage, LAUNCH, MANIFEST, PACKAGE, pageTitle } from '../../scripts/build-scorm.mjs';
import { zip } from '../../scripts/zip.mjs';
import { crc32Bitwise, unzip } from './scorm-unzip.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const hasUnzip = spawnSync('unzip', ['-v']).status === 0;

interface XmlElement {
  readonly name: string;
  readonly attrs: Readonly<Record<string, string>>;
  readonly children: XmlElement[];
  text: string;
}

const XML_ENTITIES: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };
const unescapeXml = (s: string): string => s.replace(/&(amp|lt|gt|quot|apos);/g, (_m, e: string) => XML_ENTITIES[e]!);

/** A small XML parser for the manifest: elements, attributes and text; it throws where a tag is not closed in order. */
function parseXml(xml: string): XmlElement {
  const body = xml.replace(/^<\?xml[^>]*\?>\s*/, '');
  const root: XmlElement = { name: '#document', attrs: {}, children: [], text: '' };
  const open: XmlElement[] = [root];
  for (const [token] of body.matchAll(/<[^>]+>|[^<]+/g)) {
    const top = open.at(-1)!;
    if (!token.startsWith('<')) {
      if (/[<&](?!amp;|lt;|gt;|quot;|apos;)/.test(token)) throw new Error(`bad text: ${token}`);
      top.text += unescapeXml(token);
      continue;
    }
    const closing = /^<\/([\w:.-]+)\s*>$/.exec(token);
    if (closing) {
      if (closing[1] !== top.name) throw new Error(`</${closing[1]}> closes <${top.name}>`);
      open.pop();
      continue;
    }
    const tag = /^<([\w:.-]+)((?:\s+[\w:.-]+="[^"]*")*)\s*(\/?)>$/.exec(token);
    if (!tag) throw new Error(`bad tag: ${token}`);
    const attrs = Object.fromEntries([...tag[2]!.matchAll(/([\w:.-]+)="([^"]*)"/g)].map((m) => [m[1]!, unescapeXml(m[2]!)]));
    const element: XmlElement = { name: tag[1]!, attrs, children: [], text: '' };
    top.children.push(element);
    if (!tag[3]) open.push(element);
  }
  if (open.length !== 1 || root.children.length !== 1) throw new Error('the document is not one closed element');
  return root.children[0]!;
}

const all = (e: XmlElement, name: string): XmlElement[] => e.children.filter((c) => c.name === name);
function one(e: XmlElement, name: string): XmlElement {
  const found = all(e, name);
  expect(found, `<${e.name}> has one <${name}>`).toHaveLength(1);
  return found[0]!;
}

function tempDir(): string {
  return mkdtempSync(join(tmpdir(), 'qe-scorm-test-'));
}

/** A stand-in for the single file: its <title> with an entity, and a "<title>" inside an inlined script before it. */
const SINGLE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><script type="module">const t = "<title>not this</title>";</script>
<title>Quaternions &amp; rotations —
  a test</title><style>title{}</style></head><body><p>¾ ü</p></body></html>
`;

describe('the zip writer', () => {
  it('writes entries that read back, byte for byte, with their CRC-32, deflated only where that is smaller', () => {
    // The reader's own CRC-32 gives the standard check value.
    expect(crc32Bitwise(Buffer.from('123456789'))).toBe(0xcbf43926);
    const text = Buffer.from('Q v Q* turns v. '.repeat(200));
    const noise = randomBytes(3000);
    const files = [
      { name: 'text.txt', data: text },
      { name: 'noise.bin', data: noise },
      { name: 'empty', data: Buffer.alloc(0) },
      { name: 'folder/ü.html', data: Buffer.from('<p>ü</p>') },
    ];
    const entries = unzip(zip(files, new Date(2026, 11, 17, 9, 30, 14)));
    expect(entries.map((e) => e.name)).toEqual(files.map((f) => f.name));
    for (const [i, e] of entries.entries()) expect(e.data.equals(files[i]!.data), e.name).toBe(true);
    expect(entries.map((e) => e.method)).toEqual([8, 0, 0, 0]);
    expect(entries[0]!.crc).toBe(crc32Bitwise(text));
    for (const e of entries) {
      expect(e.mode.toString(8), 'a regular file, rw-r--r--').toBe('100644');
      expect(e.flags & 0x0800, 'names in UTF-8').toBe(0x0800);
    }
  });

  it('refuses an absolute, climbing, empty or repeated name', () => {
    const data = Buffer.from('x');
    for (const name of ['/etc/x', '../x', 'a/../../x', '']) expect(() => zip([{ name, data }])).toThrow(/bad or repeated name/);
    expect(() => zip([{ name: 'a', data }, { name: 'a', data }])).toThrow(/bad or repeated name/);
  });
});

describe('the SCORM 1.2 package', () => {
  const dir = tempDir();
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const single = join(dir, LAUNCH);
  writeFileSync(single, SINGLE);
  const built = buildPackage({ single, outDir: join(dir, 'out'), version: '1.2.3' });
  const archive = readFileSync(built.path);
  const entries = unzip(archive);
  const doc = parseXml(entries.find((e) => e.name === MANIFEST)!.data.toString('utf8'));

  it('is a zip of the manifest and the single file, unchanged, at its root', () => {
    expect(built.path).toBe(join(dir, 'out', PACKAGE));
    expect(entries.map((e) => e.name)).toEqual([MANIFEST, LAUNCH]);
    expect(entries[1]!.data.equals(readFileSync(single))).toBe(true);
    if (hasUnzip) {
      // Another reader agrees: every CRC right, and the same two files.
      expect(execFileSync('unzip', ['-t', built.path], { encoding: 'utf8' })).toContain('No errors detected');
      expect(execFileSync('unzip', ['-Z1', built.path], { encoding: 'utf8' }).trim().split('\n')).toEqual([MANIFEST, LAUNCH]);
    }
  });

  it('has a SCORM 1.2 manifest: one organisation, one item titled from the page, one SCO launching the single file and listing every file', () => {
    expect(doc.name).toBe('manifest');
    expect(doc.attrs).toMatchObject({
      identifier: 'quaternion-explainer',
      version: '1.2.3',
      xmlns: 'http://www.imsproject.org/xsd/imscp_rootv1p1p2',
      'xmlns:adlcp': 'http://www.adlnet.org/xsd/adlcp_rootv1p2',
    });
    const metadata = one(doc, 'metadata');
    expect(one(metadata, 'schema').text).toBe('ADL SCORM');
    expect(one(metadata, 'schemaversion').text).toBe('1.2');

    const organizations = one(doc, 'organizations');
    const organization = one(organizations, 'organization');
    expect(organizations.attrs.default).toBe(organization.attrs.identifier);
    const title = 'Quaternions & rotations — a test';
    expect(one(organization, 'title').text).toBe(title);
    const item = one(organization, 'item');
    expect(one(item, 'title').text).toBe(title);
    expect(all(item, 'item'), 'one activity: no items inside the item').toEqual([]);

    const resource = one(one(doc, 'resources'), 'resource');
    expect(item.attrs.identifierref).toBe(resource.attrs.identifier);
    expect(resource.attrs).toMatchObject({ type: 'webcontent', 'adlcp:scormtype': 'sco', href: LAUNCH });
    const listed = all(resource, 'file').map((f) => f.attrs.href);
    expect(listed).toEqual(entries.map((e) => e.name).filter((n) => n !== MANIFEST));
    expect(listed).toContain(resource.attrs.href);
  });

  it('names the activity from the article’s own <title>', () => {
    const article = readFileSync(resolve(ROOT, 'src/index.html'), 'utf8');
    expect(pageTitle(article)).toBe('Quaternions as rotations — an interactive explainer');
    expect(() => pageTitle('<html><head><script>"<title>x</title>"</script></head></html>')).toThrow(/no <title>/);
  });

  it('is written by the script npm runs, from the single file the build wrote, and says so', () => {
    const out = join(dir, 'by-script');
    const run = spawnSync(process.execPath, ['scripts/build-scorm.mjs'], { cwd: ROOT, encoding: 'utf8', env: { ...process.env, QE_OUT_DIR: dir, QE_SCORM_DIR: out } });
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    expect(run.stdout).toContain('SCORM 1.2, “Quaternions & rotations — a test”, launching quaternions.html');
    const { version } = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as { version: string };
    expect(parseXml(unzip(readFileSync(join(out, PACKAGE)))[0]!.data.toString('utf8')).attrs.version).toBe(version);
    // No single file: it says what to run, and fails.
    const missing = spawnSync(process.execPath, ['scripts/build-scorm.mjs'], { cwd: ROOT, encoding: 'utf8', env: { ...process.env, QE_OUT_DIR: join(dir, 'none'), QE_SCORM_DIR: out } });
    expect(missing.status).toBe(1);
    expect(missing.stderr).toContain('npm run build:single');
  });
});
