// A small zip writer for the SCORM package (scripts/build-scorm.mjs): files in memory to one .zip archive, each
// deflated by node:zlib, or stored as it is where deflating would not make it smaller. No zip64, no encryption, no
// directories: an LMS's package is a few files at the archive's root. The CRC-32 of each file is node:zlib's
// (zlib.crc32, in Node since 20.15; this project needs 20.19), the same function zlib's own gzip uses.
import { crc32, deflateRawSync } from 'node:zlib';

const LOCAL_HEADER = 0x04034b50;
const CENTRAL_HEADER = 0x02014b50;
const END_OF_CENTRAL = 0x06054b50;
/** 2.0: the version of the format that has deflate; what an unzipper needs to read these entries. */
const VERSION = 20;
/** Made by "Unix" (3), so that the file mode below reaches the unpacked files (rw-r--r--, a regular file). */
const MADE_BY = (3 << 8) | VERSION;
const UNIX_FILE_MODE = 0o100644;
/** Bit 11: the names are UTF-8. */
const UTF8_NAMES = 0x0800;
const STORED = 0;
const DEFLATED = 8;
/** Sizes and offsets are 32-bit fields without zip64. */
const MAX_SIZE = 0xffffffff;

/** An MS-DOS date and time, the form zip headers keep (two-second steps, from 1980). */
function dosDateTime(date) {
  const d = date.getFullYear() < 1980 ? new Date(1980, 0, 1) : date;
  return {
    time: (d.getHours() << 11) | (d.getMinutes() << 5) | Math.floor(d.getSeconds() / 2),
    date: ((d.getFullYear() - 1980) << 9) | ((d.getMonth() + 1) << 5) | d.getDate(),
  };
}

/** One file's data as it goes into the archive: deflated, unless that is no smaller. */
function compress(data) {
  const deflated = deflateRawSync(data, { level: 9 });
  return deflated.length < data.length ? { method: DEFLATED, body: deflated } : { method: STORED, body: data };
}

/** The fields the local header and the central directory's entry share, from "version needed" to the name's length. */
function commonFields(entry) {
  const b = Buffer.alloc(26);
  b.writeUInt16LE(VERSION, 0);
  b.writeUInt16LE(UTF8_NAMES, 2);
  b.writeUInt16LE(entry.method, 4);
  b.writeUInt16LE(entry.when.time, 6);
  b.writeUInt16LE(entry.when.date, 8);
  b.writeUInt32LE(entry.crc, 10);
  b.writeUInt32LE(entry.body.length, 14);
  b.writeUInt32LE(entry.size, 18);
  b.writeUInt16LE(entry.name.length, 22);
  b.writeUInt16LE(0, 24); // no extra field
  return b;
}

function localHeader(entry) {
  const sig = Buffer.alloc(4);
  sig.writeUInt32LE(LOCAL_HEADER, 0);
  return Buffer.concat([sig, commonFields(entry), entry.name]);
}

function centralEntry(entry) {
  const head = Buffer.alloc(6);
  head.writeUInt32LE(CENTRAL_HEADER, 0);
  head.writeUInt16LE(MADE_BY, 4);
  const tail = Buffer.alloc(14);
  tail.writeUInt16LE(0, 0); // no comment
  tail.writeUInt16LE(0, 2); // disk 0
  tail.writeUInt16LE(0, 4); // internal attributes: none
  tail.writeUInt32LE((UNIX_FILE_MODE << 16) >>> 0, 6);
  tail.writeUInt32LE(entry.offset, 10);
  return Buffer.concat([head, commonFields(entry), tail, entry.name]);
}

function endOfCentral(count, size, offset) {
  const b = Buffer.alloc(22);
  b.writeUInt32LE(END_OF_CENTRAL, 0);
  b.writeUInt16LE(0, 4); // this disk
  b.writeUInt16LE(0, 6); // the disk the directory starts on
  b.writeUInt16LE(count, 8);
  b.writeUInt16LE(count, 10);
  b.writeUInt32LE(size, 12);
  b.writeUInt32LE(offset, 16);
  b.writeUInt16LE(0, 20); // no comment
  return b;
}

/**
 * The archive of `files` (each `{ name, data }`, in that order), every entry dated `date`.
 * @param {readonly { name: string; data: Buffer | Uint8Array }[]} files
 * @param {Date} [date]
 * @returns {Buffer}
 */
export function zip(files, date = new Date()) {
  const when = dosDateTime(date);
  const names = new Set();
  const parts = [];
  const entries = [];
  let offset = 0;
  for (const { name, data } of files) {
    if (!name || name.startsWith('/') || name.split('/').includes('..') || names.has(name)) throw new Error(`zip: bad or repeated name "${name}"`);
    names.add(name);
    const bytes = Buffer.from(data);
    const entry = { name: Buffer.from(name, 'utf8'), size: bytes.length, crc: crc32(bytes), when, offset, ...compress(bytes) };
    const local = localHeader(entry);
    parts.push(local, entry.body);
    entries.push(entry);
    offset += local.length + entry.body.length;
    if (offset > MAX_SIZE || bytes.length > MAX_SIZE) throw new Error('zip: over 4 GiB needs zip64, which this writer does not write');
  }
  const directory = Buffer.concat(entries.map(centralEntry));
  return Buffer.concat([...parts, directory, endOfCentral(entries.length, directory.length, offset)]);
}
