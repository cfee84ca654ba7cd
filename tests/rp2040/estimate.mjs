// fixel-sim estimate --cpu cortex-m0plus: runs the Pico scene runner
// (boards/pico/scene_runner) under rp2040js with a serialized scene (host_sim/src/scene_blob,
// docs/estimate.md) placed in flash at offset 1 MiB (0x10100000) as a 32-bit little-endian
// length and the bytes, and counts the cycles (rp2040.core.cycles) of one frame: from the
// rise of the frame pin (GP15) to its fall, while the runner renders into a sink that drops
// the lines. Prints the runner's result with the count:
//   FIXEL ESTIMATE cycles=<n> pixels_covered=<n> hash=<fnv> ok=1
//
//   node estimate.mjs --bootrom bootrom-b1.bin --image fixel_pico_scene_runner.bin --scene s.bin
//
// Exit: 0 counted, 1 the runner failed (its error line is printed) or ran past
// --max-cycles, 2 bad arguments or files.
import { GPIOPinState } from 'rp2040js';
import { fail, makeRp2040, onUartLines, readFile, runUntil } from './rp2040_emu.mjs';

const kSceneOffset = 0x100000; // boards/pico/scene_runner/scene_runner.cpp: kSceneFlash
const kSceneMax = 0x100000;
const kFramePin = 15; // fixel::pico::Pins{}.frame

const a = { maxCycles: 4e9 };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) {
  const k = argv[i], v = argv[i + 1];
  if (v === undefined) fail(2, `${k}: missing value`);
  if (k === '--bootrom') a.bootrom = v;
  else if (k === '--image') a.image = v;
  else if (k === '--scene') a.scene = v;
  else if (k === '--max-cycles') a.maxCycles = Number(v);
  else fail(2, `unknown option ${k}`);
}
for (const k of ['bootrom', 'image', 'scene']) if (!a[k]) fail(2, `--${k} is required`);

const mcu = makeRp2040(a.bootrom, a.image);
const scene = readFile(a.scene, '--scene');
if (scene.length + 4 > kSceneMax) fail(2, `--scene ${a.scene}: ${scene.length} bytes, at most ${kSceneMax - 4} fit`);
const head = Buffer.alloc(4);
head.writeUInt32LE(scene.length, 0);
mcu.flash.set(head, kSceneOffset);
mcu.flash.set(scene, kSceneOffset + 4);

let start = null, cycles = null, result = null, failure = null;
mcu.gpio[kFramePin].addListener((state, old) => {
  if (state === GPIOPinState.High && old !== GPIOPinState.High) start = mcu.core.cycles;
  else if (state === GPIOPinState.Low && start !== null && cycles === null) cycles = mcu.core.cycles - start;
});
onUartLines(mcu, (line) => {
  if (line.startsWith('FIXEL ESTIMATE error=')) failure = `the scene runner failed: ${line}`;
  else if (line.startsWith('FIXEL ESTIMATE ')) result = line.slice('FIXEL ESTIMATE '.length);
});
const stopped = runUntil(mcu, () => failure || result !== null, a.maxCycles);
if (stopped) fail(1, stopped);
if (cycles === null) fail(1, `the frame pin (GP${kFramePin}) never rose and fell: ${result}`);
console.log(`FIXEL ESTIMATE cycles=${cycles} ${result}`);
