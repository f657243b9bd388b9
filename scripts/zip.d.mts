export function zip(files: readonly { name: string; data: Buffer | Uint8Array }[], date?: Date): Buffer;
