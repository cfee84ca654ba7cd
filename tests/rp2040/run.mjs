// Runs the Pico example (examples/pico) under rp2040js: RP2040 core 0, SPI0, DMA, timer,
// UART0 emulated; the ST7789 is not emulated here. Every byte SPI0 shifts out is logged
// with the D/C pin's level at that moment, the reset pin's edges and the frame pin's
// falling edges, for tests/rp2040/rp2040_check.cpp to replay into fixel's ST7789
// simulator. SPI0 is timed like the wire: a byte takes 8 bit times at the clock the
// firmware configured (rp2040js's clk_peri and divisors), so the DMA and the FIFO see the
// link's real back-pressure.
//
//   node run.mjs --bootrom bootrom-b1.bin --image fixel_pico_spin.bin --log spi.log \
//                --uart uart.txt --frames 3
//
// Log records: kind u8, t_us u32 LE, n u32 LE, n bytes. Kinds: 0 bytes with D/C low,
// 1 bytes with D/C high, 2 reset asserted, 3 reset released, 4 frame end.
// uart.txt gets every line the firmware printed on UART0 (its per-frame stats).
// Prints "FIXEL RP2040 frame k cycles=... wait_cycles=..." per frame (rp2040.core.cycles
// from the frame pin's rise to its fall; of those, the cycles the wait pin was high: the
// CPU waiting for the link or a free line buffer) and a summary. Exit: 0 done, 1 the firmware failed, ran past
// its cycle budget or waited more than --max-wait-percent of its frames, 2 bad arguments or files.
import { writeFileSync } from 'node:fs';
import { GPIOPinState } from 'rp2040js';
import { fail, makeRp2040, onUartLines, runUntil } from './rp2040_emu.mjs';

function parseArgs(argv) {
  const a = { frames: 3, maxCycles: 2e9 };
  for (let i = 0; i < argv.length; i += 2) {
    const k = argv[i], v = argv[i + 1];
    if (v === undefined) fail(2, `${k}: missing value`);
    if (k === '--bootrom') a.bootrom = v;
    else if (k === '--image') a.image = v;
    else if (k === '--log') a.log = v;
    else if (k === '--uart') a.uart = v;
    else if (k === '--frames') a.frames = Number(v);
    else if (k === '--max-cycles') a.maxCycles = Number(v);
    else if (k === '--max-wait-percent') a.maxWaitPercent = Number(v);
    else fail(2, `unknown option ${k}`);
  }
  for (const k of ['bootrom', 'image', 'log', 'uart']) if (!a[k]) fail(2, `--${k} is required`);
  if (!Number.isInteger(a.frames) || a.frames < 1) fail(2, '--frames: a positive integer');
  if (a.maxWaitPercent !== undefined && !(a.maxWaitPercent >= 0 && a.maxWaitPercent <= 100))
    fail(2, '--max-wait-percent: a number in 0..100');
  return a;
}

const args = parseArgs(process.argv.slice(2));
const mcu = makeRp2040(args.bootrom, args.image);
const { clock, core } = mcu;

// The log, as a list of chunks; a byte run is closed when D/C changes or the link idles.
const chunks = [];
let run = null; // { dc, t_us, bytes: [] }
let lastByteEndNs = -1;
const nowUs = () => Math.floor(clock.nanos / 1000);
function closeRun() {
  if (!run) return;
  const head = Buffer.alloc(9);
  head.writeUInt8(run.dc, 0);
  head.writeUInt32LE(run.t_us, 1);
  head.writeUInt32LE(run.bytes.length, 5);
  chunks.push(head, Buffer.from(run.bytes));
  run = null;
}
function event(kind) {
  closeRun();
  const head = Buffer.alloc(9);
  head.writeUInt8(kind, 0);
  head.writeUInt32LE(nowUs(), 1);
  chunks.push(head);
}

// Pins come from the firmware's first UART line (boards/pico: fixel::pico::Pins).
let pins = null;
let failure = null;
const framesDone = [];
const statsLines = [];
const uartLines = [];
let frameStart = null;
let spiBytes = 0, frameSpiStart = 0;
let waitCycles = 0, waitStart = null; // cycles with the wait pin high, this frame

function onPins(line) {
  const m = {};
  for (const [, k, v] of line.matchAll(/(\w+)=(\d+)/g)) m[k] = Number(v);
  for (const k of ['dc', 'reset', 'frame']) if (m[k] === undefined) failure = `pins line without ${k}: ${line}`;
  pins = m;
  mcu.gpio[m.reset].addListener((state) => event(state === GPIOPinState.Low ? 2 : 3));
  if (m.wait !== undefined) {
    mcu.gpio[m.wait].addListener((state, old) => {
      if (state === GPIOPinState.High && old !== GPIOPinState.High) waitStart = core.cycles;
      else if (state === GPIOPinState.Low && waitStart !== null) {
        if (frameStart !== null) waitCycles += core.cycles - Math.max(waitStart, frameStart);
        waitStart = null;
      }
    });
  }
  mcu.gpio[m.frame].addListener((state, old) => {
    if (state === GPIOPinState.High && old !== GPIOPinState.High) {
      frameStart = core.cycles;
      frameSpiStart = spiBytes;
      waitCycles = 0;
    } else if (state === GPIOPinState.Low && frameStart !== null) {
      event(4);
      const k = framesDone.length;
      framesDone.push({ cycles: core.cycles - frameStart, spiBytes: spiBytes - frameSpiStart, waitCycles });
      frameStart = null;
      console.log(`FIXEL RP2040 frame ${k} cycles=${framesDone[k].cycles} wait_cycles=${waitCycles} ` +
        `spi_bytes=${framesDone[k].spiBytes}`);
    }
  });
}

onUartLines(mcu, (line) => {
  console.log(`uart: ${line}`);
  uartLines.push(line);
  if (line.startsWith('FIXEL PICO pins ')) onPins(line);
  else if (line.startsWith('FIXEL PICO frame=')) statsLines.push(line);
  else if (line.startsWith('FIXEL PICO halt')) failure = `firmware halted: ${line}`;
});

mcu.spi[0].onTransmit = (value) => {
  if (!pins) {
    failure = 'SPI0 sent a byte before the firmware reported its pins';
    return;
  }
  const hz = mcu.spi[0].clockFrequency;
  if (!(hz > 0)) {
    failure = 'SPI0 sent a byte with no clock configured';
    return;
  }
  const dc = mcu.gpio[pins.dc].outputValue ? 1 : 0;
  const startNs = clock.nanos;
  if (!run || run.dc !== dc || startNs - lastByteEndNs > 1000) {
    closeRun();
    run = { dc, t_us: nowUs(), bytes: [] };
  }
  run.bytes.push(value & 0xff);
  spiBytes++;
  const byteNs = 8e9 / hz;
  lastByteEndNs = startNs + byteNs;
  spiAlarm.schedule(byteNs);
};
const spiAlarm = clock.createAlarm(() => mcu.spi[0].completeTransmit(0));

const t0 = Date.now();
const stopped = runUntil(mcu, () => failure || (framesDone.length >= args.frames && statsLines.length >= args.frames),
  args.maxCycles);
if (stopped && !failure) failure = `${stopped} (${framesDone.length} of ${args.frames} frames done)`;
closeRun();
writeFileSync(args.log, Buffer.concat(chunks));
writeFileSync(args.uart, uartLines.map((l) => `${l}\n`).join(''));
const wallS = (Date.now() - t0) / 1000;
if (failure) fail(1, failure);

// Summary: the frames' cycles at clk_sys, against what the SPI link alone allows.
const spiHz = mcu.spi[0].clockFrequency;
const cyc = framesDone.slice(0, args.frames).map((f) => f.cycles);
const mean = cyc.reduce((s, c) => s + c, 0) / cyc.length;
const waitMean = framesDone.slice(0, args.frames).reduce((s, f) => s + f.waitCycles, 0) / cyc.length;
const linkFps = spiHz / (240 * 240 * 16);
const bytes = framesDone[0].spiBytes;
console.log(`FIXEL RP2040 clk_sys=${mcu.clkSys} spi=${spiHz} frames=${cyc.length} ` +
  `cycles_mean=${Math.round(mean)} cycles_min=${Math.min(...cyc)} cycles_max=${Math.max(...cyc)} ` +
  `wait_cycles_mean=${Math.round(waitMean)} (${(waitMean / mean * 100).toFixed(1)} % of the frame)`);
console.log(`FIXEL RP2040 fps=${(mcu.clkSys / mean).toFixed(2)} at ${mcu.clkSys / 1e6} MHz ` +
  `(frame ${(mean / mcu.clkSys * 1e3).toFixed(2)} ms); SPI link limit ${linkFps.toFixed(2)} fps ` +
  `(240x240x16 bits at ${spiHz / 1e6} MHz, ${(240 * 240 * 16 / spiHz * 1e3).toFixed(2)} ms); ` +
  `link busy ${((bytes * 8 / spiHz) / (mean / mcu.clkSys) * 100).toFixed(1)} % of the frame`);
console.log(`FIXEL RP2040 emulated ${core.cycles} cycles in ${wallS.toFixed(1)} s`);

// The overlap: with DMA the CPU waits only where a line renders faster than the previous
// one sends, and for the frame's last line; blocking output waits for every line (17 % of
// the frame on the Pico example). A wait of 0 means the wait pin was never seen.
if (args.maxWaitPercent !== undefined) {
  const waitPercent = (waitMean / mean) * 100;
  if (waitMean === 0) fail(1, 'the wait pin never went high: the overlap cannot be measured');
  if (waitPercent > args.maxWaitPercent)
    fail(1, `the CPU waited ${waitPercent.toFixed(1)} % of the frame for the link or a line buffer, ` +
      `more than --max-wait-percent ${args.maxWaitPercent}: rendering and sending do not overlap`);
}
