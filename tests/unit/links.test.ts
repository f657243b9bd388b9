// The addresses the pages link to and the embed codes carry (src/ui/links.ts): the folder build's pages beside one
// another, and the single file, which is every page at once and, opened from disk, must not write its disk path into
// a code that will be uploaded elsewhere.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { articlePage, embedCodeAddress, embedPage, instructorsLink, relativeOnDisk } from '../../src/ui/links.ts';

const SERVED = 'https://courses.example/math101/quaternions/index.html?theme=dark#demo-rotate-vector';
const ON_DISK = 'file:///tmp/course%20notes/quaternions.html?demo=rotate-vector&angle=90#top';

describe('relativeOnDisk', () => {
  it('gives a file on disk as its own name with its query and fragment', () => {
    expect(relativeOnDisk(ON_DISK)).toBe('quaternions.html?demo=rotate-vector&angle=90#top');
    // Renamed, the file still names itself.
    expect(relativeOnDisk('file:///C:/Users/me/Desktop/rotations.html?demo=')).toBe('rotations.html?demo=');
  });
  it('keeps an address served over http(s) as it is', () => {
    expect(relativeOnDisk(SERVED)).toBe(SERVED);
    expect(relativeOnDisk('http://127.0.0.1:4173/quaternions.html?demo=errata')).toBe('http://127.0.0.1:4173/quaternions.html?demo=errata');
  });
});

describe('the folder build', () => {
  it('links to the pages beside the one the reader is on, and keeps embed addresses absolute', () => {
    expect(articlePage(SERVED)).toBe('https://courses.example/math101/quaternions/');
    expect(embedPage(SERVED)).toBe('https://courses.example/math101/quaternions/embed.html');
    expect(instructorsLink(SERVED)).toBe('https://courses.example/math101/quaternions/instructors.html');
    expect(embedCodeAddress('file:///tmp/dist/embed.html?demo=errata')).toBe('file:///tmp/dist/embed.html?demo=errata');
  });
});

describe('the single file (vite build --mode single)', () => {
  afterEach(() => {
    vi.unstubAllEnvs();
    vi.resetModules();
  });
  async function singleLinks(): Promise<typeof import('../../src/ui/links.ts')> {
    vi.stubEnv('MODE', 'single');
    vi.resetModules();
    return await import('../../src/ui/links.ts');
  }
  it('is its own embed page and instructors’ page', async () => {
    const links = await singleLinks();
    expect(links.SINGLE_FILE).toBe(true);
    expect(links.embedPage(ON_DISK)).toBe('file:///tmp/course%20notes/quaternions.html');
    expect(links.instructorsLink(ON_DISK)).toBe('file:///tmp/course%20notes/quaternions.html?page=instructors');
  });
  it('writes a relative embed address from disk, an absolute one when served', async () => {
    const links = await singleLinks();
    expect(links.embedCodeAddress(ON_DISK)).toBe('quaternions.html?demo=rotate-vector&angle=90#top');
    const served = 'https://lms.example/pluginfile/quaternions.html?demo=errata';
    expect(links.embedCodeAddress(served)).toBe(served);
  });
});
