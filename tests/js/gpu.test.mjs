// The page's drawing mode (web/src/gpu.js): software rasterisers are told from GPUs by their renderer strings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { isSoftware } from '../../src/basinviz/web/src/gpu.js';

test('software rasterisers are recognised', () => {
  for (const name of [
    'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',  // headless chromium
    'Google SwiftShader',
    'llvmpipe (LLVM 15.0.6, 256 bits)',  // Mesa without a GPU
    'ANGLE (Mesa, llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5)',
    'softpipe',
    'Microsoft Basic Render Driver',
  ]) assert.equal(isSoftware(name), true, name);
});

test('GPUs and unknown renderers are not', () => {
  for (const name of [
    'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 (0x00002504) Direct3D11 vs_5_0 ps_5_0, D3D11)',
    'ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)',
    'Apple M1',
    'AMD Radeon Pro 5500M OpenGL Engine',
    'WebKit WebGL',
    '',
    undefined,
  ]) assert.equal(isSoftware(name), false, String(name));
});
