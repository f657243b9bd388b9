// Which renderers the stage takes for software ones (src/stage/context.ts): those it draws for without multisampling.
// The names are as browsers give them (WEBGL_debug_renderer_info's unmasked renderer, or Firefox's RENDERER).
import { describe, expect, it } from 'vitest';
import { drawsInSoftware } from '../../../src/stage/context.ts';

describe('drawsInSoftware', () => {
  it.each([
    'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',
    'Google SwiftShader',
    'llvmpipe (LLVM 15.0.7, 256 bits)',
    'ANGLE (Mesa, llvmpipe (LLVM 19.1.7 256 bits), OpenGL 4.5)',
    'softpipe',
    'ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0, D3D11)',
  ])('software: %s', (name) => expect(drawsInSoftware(name)).toBe(true));

  it.each([
    'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 (0x00002503) Direct3D11 vs_5_0 ps_5_0, D3D11)',
    'ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)',
    'ANGLE (Apple, ANGLE Metal Renderer: Apple M2, Unspecified Version)',
    'Apple GPU',
    'Adreno (TM) 730',
    'Mali-G78',
    'AMD Radeon Pro 5500M OpenGL Engine',
    'Hardware Warp Drive 9000',
    '',
  ])('a GPU (or nothing said): %s', (name) => expect(drawsInSoftware(name)).toBe(false));
});
