#!/usr/bin/env node
// The SCORM 1.2 package (issue 21): the single-file article (`vite build --mode single`, dist-single/quaternions.html)
// and an imsmanifest.xml in one zip, which an LMS imports as one activity. The manifest has one organisation with one
// item, titled from the page's <title>, launching one resource, a SCO: the single file, which finds the LMS's SCORM API
// and reports the reader's score to it (src/pages/scorm.ts). `npm run build:scorm` builds the single file, then runs
// this; run alone, it packages the single file already built.
//   QE_OUT_DIR   where the single file is (the folder vite.config.ts built it into; default dist-single)
//   QE_SCORM_DIR where the package goes (default dist-scorm)
// The package holds no copy of the SCORM schema files (.xsd): LMSs read a manifest without them, and the manifest
// names none.
import { mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { zip } from './zip.mjs';

const ROOT = resolve(import.meta.dirname, '..');
export const MANIFEST = 'imsmanifest.xml';
export const LAUNCH = 'quaternions.html';
export const PACKAGE = 'quaternions-scorm12.zip';

const ENTITIES = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' };

function decodeEntities(text) {
  return text.replace(/&(#x[\da-f]+|#\d+|[a-z]+);/gi, (whole, name) => {
    if (name[0] === '#') return String.fromCodePoint(name[1] === 'x' || name[1] === 'X' ? parseInt(name.slice(2), 16) : Number(name.slice(1)));
    return ENTITIES[name.toLowerCase()] ?? whole;
  });
}

function xmlText(text) {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&apos;');
}

/**
 * The page's title as a reader sees it in the tab: its <title>'s text, entities decoded, spaces collapsed. The
 * single file's inlined scripts and styles are cut out first, so that a "<title>" inside their code is not taken.
 * @param {string} html
 */
export function pageTitle(html) {
  const markup = html.replace(/<(script|style)\b[^>]*>[\s\S]*?<\/\1>/gi, '');
  const found = /<title>([\s\S]*?)<\/title>/i.exec(markup);
  const title = found ? decodeEntities(found[1]).replace(/\s+/g, ' ').trim() : '';
  if (!title) throw new Error('build-scorm: the page has no <title> to name the activity');
  return title;
}

/**
 * The SCORM 1.2 manifest (IMS Content Packaging 1.1.2 with ADL's SCORM 1.2 extensions): one organisation, one item,
 * one SCO resource whose href is the launch file and which lists every file of the package but the manifest.
 * @param {{ title: string; version: string; launch: string; files: readonly string[] }} p
 */
export function manifest({ title, version, launch, files }) {
  const t = xmlText(title);
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="quaternion-explainer" version="${xmlText(version)}"
          xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
          xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="quaternion-explainer-organization">
    <organization identifier="quaternion-explainer-organization">
      <title>${t}</title>
      <item identifier="quaternion-explainer-item" identifierref="quaternion-explainer-article" isvisible="true">
        <title>${t}</title>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="quaternion-explainer-article" type="webcontent" adlcp:scormtype="sco" href="${xmlText(launch)}">
${files.map((f) => `      <file href="${xmlText(f)}"/>`).join('\n')}
    </resource>
  </resources>
</manifest>
`;
}

/**
 * Packages the single file at `single` into `outDir`/quaternions-scorm12.zip, dated as the single file is.
 * @param {{ single: string; outDir: string; version: string }} p
 * @returns {{ path: string; title: string; manifest: string; bytes: number }}
 */
export function buildPackage({ single, outDir, version }) {
  let html;
  try {
    html = readFileSync(single);
  } catch {
    throw new Error(`build-scorm: no single file at ${single} (npm run build:single writes it)`);
  }
  const title = pageTitle(html.toString('utf8'));
  const xml = manifest({ title, version, launch: LAUNCH, files: [LAUNCH] });
  const archive = zip(
    [
      { name: MANIFEST, data: Buffer.from(xml, 'utf8') },
      { name: LAUNCH, data: html },
    ],
    statSync(single).mtime,
  );
  mkdirSync(outDir, { recursive: true });
  const path = resolve(outDir, PACKAGE);
  writeFileSync(path, archive);
  return { path, title, manifest: xml, bytes: archive.length };
}

function main() {
  const { version } = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8'));
  const single = resolve(ROOT, process.env.QE_OUT_DIR ?? 'dist-single', LAUNCH);
  const outDir = resolve(ROOT, process.env.QE_SCORM_DIR ?? 'dist-scorm');
  const built = buildPackage({ single, outDir, version });
  const shown = relative(process.cwd(), built.path);
  console.log(`wrote ${shown.startsWith('..') ? built.path : shown} (${(built.bytes / 1024).toFixed(0)} KiB): SCORM 1.2, “${built.title}”, launching ${LAUNCH}`);
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  try {
    main();
  } catch (err) {
    console.error(err instanceof Error ? err.message : err);
    process.exit(1);
  }
}
