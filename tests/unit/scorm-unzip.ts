// A zip reader for the tests of the SCORM package (tests/unit/scorm.test.ts, tests/e2e/scorm.spec.ts), written apart
// from the writer (scripts/zip.mjs) so that it checks it: it reads the central directory from the end record, each
// entry's local header, inflates, and checks every size and CRC-32, with its own bit-by-bit CRC (the writer uses
// node:zlib's). It throws on anything it does not expect.
import { inflateRawSync } from 'node:zlib';

export interface ZipEntry {
  readonly name: string;
  readonly method: number;
  readonly crc: number;
  readonly data: Buffer;
  /** The Unix mode in the high half of the external attributes (0 where the archive was made elsewhere). */
  readonly mode: number;
  /** The general-purpose flags, as the central directory gives them. */
  readonly flags: number;
}

/** CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), one bit at a time. */
export function crc32Bitwise(data: Uint8Array): number {
  let crc = 0xffffffff;
  for (const byte of data) {
    crc ^= byte;
    for (let bit = 0; bit < 8; bit++) crc = crc & 1 ? (crc >>> 1) ^ 0xedb88320 : crc >>> 1;
  }
  return (crc ^ 0xffffffff) >>> 0;
}

function fail(why: string): never {
  throw new Error(`unzip: ${why}`);
}

function endRecord(zip: Buffer): number {
  // The end record is the last 22 bytes when the archive has no comment; look back further for one that has.
  for (let at = zip.length - 22; at >= Math.max(0, zip.length - 22 - 0xffff); at--) {
    if (zip.readUInt32LE(at) === 0x06054b50) return at;
  }
  return fail('no end-of-central-directory record');
}

function entryAt(zip: Buffer, at: number): { entry: ZipEntry; next: number } {
  if (zip.readUInt32LE(at) !== 0x02014b50) fail(`no central header at ${at}`);
  const flags = zip.readUInt16LE(at + 8);
  const method = zip.readUInt16LE(at + 10);
  const crc = zip.readUInt32LE(at + 16);
  const packed = zip.readUInt32LE(at + 20);
  const size = zip.readUInt32LE(at + 24);
  const nameLength = zip.readUInt16LE(at + 28);
  const skip = nameLength + zip.readUInt16LE(at + 30) + zip.readUInt16LE(at + 32);
  const mode = zip.readUInt32LE(at + 38) >>> 16;
  const local = zip.readUInt32LE(at + 42);
  const name = zip.subarray(at + 46, at + 46 + nameLength).toString('utf8');
  if (zip.readUInt32LE(local) !== 0x04034b50) fail(`${name}: no local header at ${local}`);
  if (zip.readUInt16LE(local + 8) !== method || zip.readUInt32LE(local + 14) !== crc || zip.readUInt32LE(local + 18) !== packed || zip.readUInt32LE(local + 22) !== size) {
    fail(`${name}: the local header differs from the central directory`);
  }
  const localName = zip.subarray(local + 30, local + 30 + zip.readUInt16LE(local + 26)).toString('utf8');
  if (localName !== name) fail(`${name}: the local header names ${localName}`);
  const start = local + 30 + zip.readUInt16LE(local + 26) + zip.readUInt16LE(local + 28);
  const body = zip.subarray(start, start + packed);
  const data = method === 0 ? Buffer.from(body) : method === 8 ? inflateRawSync(body) : fail(`${name}: method ${method}`);
  if (data.length !== size) fail(`${name}: ${data.length} bytes, the header says ${size}`);
  if (crc32Bitwise(data) !== crc) fail(`${name}: CRC-32 ${crc32Bitwise(data).toString(16)}, the header says ${crc.toString(16)}`);
  return { entry: { name, method, crc, data, mode, flags }, next: at + 46 + skip };
}

/** Every entry of the archive, in the central directory's order. */
export function unzip(zip: Buffer): ZipEntry[] {
  const end = endRecord(zip);
  const count = zip.readUInt16LE(end + 10);
  if (zip.readUInt16LE(end + 8) !== count) fail('entries on this disk and in all differ');
  const size = zip.readUInt32LE(end + 12);
  let at = zip.readUInt32LE(end + 16);
  if (at + size !== end) fail('the central directory does not end where the end record starts');
  const entries: ZipEntry[] = [];
  for (let i = 0; i < count; i++) {
    const read = entryAt(zip, at);
    entries.push(read.entry);
    at = read.next;
  }
  if (at !== end) fail('the central directory holds more than its entries');
  return entries;
}
