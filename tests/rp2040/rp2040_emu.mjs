// What run.mjs (the Pico example's test) and estimate.mjs (fixel-sim estimate --cpu
// cortex-m0plus) share: an rp2040js RP2040 with the boot ROM and a flash image loaded, and
// the run loop. rp2040js emulates core 0 and counts its cycles (rp2040.core.cycles).
import { readFileSync } from 'node:fs';
import { ConsoleLogger, LogLevel, RP2040 } from 'rp2040js';

export function fail(code, msg) {
  console.error(`${process.argv[1].split('/').pop()}: ${msg}`);
  process.exit(code);
}

export function readFile(path, what) {
  try {
    return readFileSync(path);
  } catch (e) {
    fail(2, `${what} ${path}: ${e.message}`);
  }
}

// The RP2040 with `bootrom` (16 KiB, --bootrom) and `image` at flash offset 0, about to
// run the image's boot stage 2 at 0x10000000.
export function makeRp2040(bootromPath, imagePath) {
  const rom = readFile(bootromPath, '--bootrom');
  if (rom.length !== 16384) fail(2, `--bootrom ${bootromPath}: ${rom.length} bytes, expected 16384`);
  const image = readFile(imagePath, '--image');
  const mcu = new RP2040();
  mcu.logger = new ConsoleLogger(LogLevel.Error); // not the core's note on every SEV
  mcu.loadBootrom(new Uint32Array(rom.buffer, rom.byteOffset, rom.length / 4));
  mcu.flash.set(image, 0);
  mcu.core.PC = 0x10000000;
  return mcu;
}

// Runs one instruction at a time, the clock advanced by its cycles at clk_sys (which
// follows the firmware's PLL set-up); WFE/WFI skip to the next timer/SPI event. Stops when
// done() is true (returns null) or with the reason it could not get there.
export function runUntil(mcu, done, maxCycles) {
  const { clock, core } = mcu;
  for (;;) {
    const why = done();
    if (why === true) return null;
    if (typeof why === 'string') return why;
    if (core.cycles > maxCycles) return `not done within ${maxCycles} cycles`;
    if (core.waiting) {
      const dt = clock.nanosToNextAlarm;
      if (dt <= 0) return `core waits for an event that is never scheduled (PC 0x${core.PC.toString(16)})`;
      clock.tick(dt);
    } else {
      const cycles = core.executeInstruction();
      clock.tick((cycles * 1e9) / mcu.clkSys);
    }
  }
}

// Calls onLine(text) for every line the firmware prints on UART0.
export function onUartLines(mcu, onLine) {
  let line = '';
  mcu.uart[0].onByte = (b) => {
    if (b === 10) {
      const l = line;
      line = '';
      onLine(l);
    } else if (b !== 13) line += String.fromCharCode(b);
  };
}
