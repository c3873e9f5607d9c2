// What the browser tests share: a real mlab serving a mission, Debian's chromium
// driven by puppeteer-core (never a downloaded browser), screenshots read pixel by
// pixel, and bounded waits (a test that goes wrong ends; nothing is timed).

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';

export const MLAB = process.env.MLAB;
export const MISSIONS = process.env.COHORT_MISSIONS_DIR;
export const CORPUS = process.env.COHORT_CORPUS_DIR;
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
export const CORPUS_SKIPPED = `skipped: the MissionLab corpus is not at ${CORPUS}`;

export function fail(message) {
  throw new Error(message);
}

export function check(condition, message) {
  if (!condition) fail(message);
}

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Waits until `predicate()` is true (polled), or fails after `limit_ms` with `what`.
export async function until(what, predicate, limit_ms = 60000) {
  const end = Date.now() + limit_ms;
  for (;;) {
    const value = await predicate();
    if (value) return value;
    if (Date.now() > end) fail(`waited ${limit_ms / 1000} s for ${what}`);
    await sleep(100);
  }
}

// The corpus's demos folder, or null (the caller prints CORPUS_SKIPPED; under CI a
// missing corpus fails instead).
export function corpusDemos() {
  const demos = CORPUS && path.join(CORPUS, 'mlab-2.0_demos');
  if (demos && fs.existsSync(demos)) return demos;
  if (process.env.CI === 'true') fail(`the MissionLab corpus is not at ${CORPUS} (CI needs it)`);
  return null;
}

// `mlab run ... --serve` (or any mlab command that serves); resolves once it has
// printed the console's address.
export class Mlab {
  constructor(args) {
    this.output = '';
    this.exited = null;
    this.child = spawn(MLAB, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    const take = (chunk) => { this.output += chunk.toString(); };
    this.child.stdout.on('data', take);
    this.child.stderr.on('data', take);
    this.child.on('exit', (code, signal) => { this.exited = { code, signal }; });
  }

  async url() {
    const line = await until('mlab to print the console\'s address', () => {
      if (this.exited) fail(`mlab exited (${JSON.stringify(this.exited)}):\n${this.output}`);
      return this.output.match(/mlab: console at (\S+)/);
    }, 30000);
    return line[1];
  }

  token() {
    const m = this.output.match(/the console's token is (\S+)/);
    return m ? m[1] : null;
  }

  async stop() {
    if (this.exited) return this.exited;
    this.child.kill('SIGINT');
    await until('mlab to stop', () => this.exited, 30000);
    return this.exited;
  }
}

export async function launchBrowser() {
  let puppeteer;
  try {
    puppeteer = (await import('puppeteer-core')).default;
  } catch (e) {
    fail(`puppeteer-core is not installed in tests/console/browser (bash scripts/setup installs it): ${e.message}`);
  }
  check(fs.existsSync(CHROMIUM), `no chromium at ${CHROMIUM} (bash scripts/setup installs Debian's)`);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'cohort-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--headless', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', `--user-data-dir=${profile}`],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}

// A page on the console at `url`, whose errors fail the test.
export async function openConsole(browser, url, width = 1400, height = 860) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewport({ width, height });
  await page.goto(url);
  page.errors = errors;
  await until('the page to get its scene and a frame', () =>
    page.evaluate(() => window.cohortConsole && window.cohortConsole.scene !== null && window.cohortConsole.frames > 0));
  return page;
}

export const lastFrame = (page) => page.evaluate(() => window.cohortConsole.frame);

// The team's centre in the last frame, [x, y].
export async function teamCentre(page) {
  const f = await lastFrame(page);
  const alive = f.robots.filter((r) => r[4] === 1);
  const x = alive.reduce((s, r) => s + r[1], 0) / alive.length;
  const y = alive.reduce((s, r) => s + r[2], 0) / alive.length;
  return [x, y];
}

// Waits for mlab's answer to the page's latest action (the page's own request id).
export async function lastReply(page, what) {
  return until(`mlab's answer to ${what}`, () =>
    page.evaluate((w) => window.cohortConsole.replies.find((r) => r.text.startsWith(w)), what), 20000);
}

// A PNG (8-bit RGB or RGBA, not interlaced: what chromium's screenshots are) as
// {width, height, pixel(x, y) -> [r, g, b]}.
export function decodePng(buffer) {
  let offset = 8;
  let width = 0, height = 0, channels = 0;
  const data = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString('ascii', offset + 4, offset + 8);
    const body = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      check(body[8] === 8 && body[12] === 0, 'a PNG of 8-bit channels, not interlaced');
      channels = { 2: 3, 6: 4 }[body[9]];
      check(channels, `a PNG of colour type ${body[9]}`);
    } else if (type === 'IDAT') {
      data.push(body);
    }
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? pixels[y * stride + i - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + i] : 0;
      const c = y > 0 && i >= channels ? pixels[(y - 1) * stride + i - channels] : 0;
      let v = row[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      pixels[y * stride + i] = v & 255;
    }
  }
  return {
    width,
    height,
    pixel: (x, y) => {
      const i = y * stride + x * channels;
      return [pixels[i], pixels[i + 1], pixels[i + 2]];
    },
  };
}

// How many pixels of `image` are within `tolerance` of the colour '#rrggbb'.
export function countColour(image, hex, tolerance = 12) {
  const n = parseInt(hex.slice(1), 16);
  const want = [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  let count = 0;
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      const p = image.pixel(x, y);
      if (Math.abs(p[0] - want[0]) <= tolerance && Math.abs(p[1] - want[1]) <= tolerance &&
          Math.abs(p[2] - want[2]) <= tolerance) count++;
    }
  return count;
}

// The map's pixels.
export async function mapScreenshot(page, file) {
  const map = await page.$('#map');
  const png = await map.screenshot(file ? { path: file } : {});
  return decodePng(Buffer.from(png));
}
