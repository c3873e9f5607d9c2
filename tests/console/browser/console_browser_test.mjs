// The web console in a real browser (ctest label browser): Debian's chromium on a
// real mlab serving missions/dogleg (and a corpus mission when the corpus is there).
//
//   node console_browser_test.mjs SCENARIO
//
// MLAB, COHORT_MISSIONS_DIR and COHORT_CORPUS_DIR come from ctest; CHROMIUM defaults
// to /usr/bin/chromium. Exit 0 passed, 1 failed (the reason on stderr); a corpus
// scenario without the corpus prints the corpus skip line and exits 0 (ctest counts
// it as skipped).

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {
  MISSIONS, CORPUS_SKIPPED, Mlab, check, corpusDemos, countColour, fail, lastFrame, lastReply, launchBrowser,
  mapScreenshot, openConsole, sleep, teamCentre, until,
} from './harness.mjs';

const dogleg = path.join(MISSIONS, 'dogleg');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'cohort-console-'));

// A served run in process on any free loopback port, `args` added.
function serve(mission, args = []) {
  return new Mlab(['run', '--inproc', '--serve', '127.0.0.1:0', ...args, mission]);
}

// The page draws the overlay, the obstacles and the robots, and the robots move.
async function draws(browser, mission, extra) {
  const mlab = serve(mission, ['--realtime=10', ...extra]);
  try {
    const page = await openConsole(browser, await mlab.url());
    const scene = await page.evaluate(() => window.cohortConsole.scene);
    check(scene.robots.length > 0, 'the scene has robots');
    await until('the robots to move', async () => (await lastFrame(page)).t > 5);
    const first = await mapScreenshot(page, path.join(tmp, 'first.png'));
    const before = await teamCentre(page);
    const white = countColour(first, '#ffffff', 2);
    check(white > first.width * first.height * 0.3, `the map is drawn on white (${white} white pixels)`);
    const obstacles = countColour(first, scene.style.OBSTACLE, 6);
    check(obstacles > 100, `the obstacles are drawn (${obstacles} pixels of ${scene.style.OBSTACLE})`);
    const measures = new Set(scene.measures.map((m) => m.kind));
    for (const kind of ['PP', 'AA', 'OBJ']) {
      if (!measures.has(kind)) continue;
      const n = countColour(first, scene.style[kind], 10);
      check(n > 20, `the overlay's ${kind} measures are drawn (${n} pixels of ${scene.style[kind]})`);
    }
    for (const r of scene.robots.slice(0, 4)) {
      const n = countColour(first, r.colour, 10);
      check(n > 20, `robot ${r.name} and its trail are drawn (${n} pixels of ${r.colour})`);
    }
    await until('the team to move on', async () => {
      const now = await teamCentre(page);
      return Math.hypot(now[0] - before[0], now[1] - before[1]) > 10;
    });
    const second = await mapScreenshot(page, path.join(tmp, 'second.png'));
    let changed = 0;
    for (let y = 0; y < first.height; y += 2)
      for (let x = 0; x < first.width; x += 2) {
        const a = first.pixel(x, y), b = second.pixel(x, y);
        if (a[0] !== b[0] || a[1] !== b[1] || a[2] !== b[2]) changed++;
      }
    check(changed > 50, `the moving robots change the picture (${changed} sampled pixels)`);
    check(page.errors.length === 0, `no error on the page: ${page.errors.join('; ')}`);
  } finally {
    await mlab.stop();
  }
}

const scenarios = {
  // The page loads and draws the overlay and moving robots (pixels of screenshots).
  async 'draws the overlay and moving robots'(browser) {
    await draws(browser, dogleg, []);
  },

  // The same on a corpus mission, unmodified.
  async 'draws a corpus mission'(browser) {
    const demos = corpusDemos();
    if (!demos) return console.log(CORPUS_SKIPPED);
    await draws(browser, path.join(demos, 'example_formation'), ['--max-time', '600']);
  },

  // The steps advance, and the page highlights the current one.
  async 'the steps advance'(browser) {
    const mlab = serve(dogleg, ['--realtime=30']);
    try {
      const page = await openConsole(browser, await mlab.url());
      const current = () => page.$eval('#steps .step.current', (li) => Number(li.dataset.index));
      const first = await until('a step to be under way', async () => {
        const step = (await lastFrame(page)).step;
        return step >= 1 && step < 4 ? step : null;
      });
      await until(`the page to highlight step ${first}`, async () => (await current()) === first);
      await until('the next step', async () => (await lastFrame(page)).step > first, 120000);
      const next = (await lastFrame(page)).step;
      await until(`the page to highlight step ${next}`, async () => (await current()) >= next);
      check(await page.$eval(`#steps li[data-index="${first}"]`, (li) => li.classList.contains('done')),
        `step ${first} is marked done`);
    } finally {
      await mlab.stop();
    }
  },

  // Pause stops simulated time; step lets one tick pass; resume lets it go on.
  async 'pause stops simulated time'(browser) {
    const mlab = serve(dogleg, ['--realtime=10']);
    try {
      const page = await openConsole(browser, await mlab.url());
      await until('the run to go', async () => (await lastFrame(page)).t > 1);
      await page.click('#pause');
      check((await lastReply(page, 'pause')).ok, 'pause is carried out');
      await until('the page to show the pause', async () => (await lastFrame(page)).pace.paused);
      const paused = (await lastFrame(page)).t;
      const frames = await page.evaluate(() => window.cohortConsole.frames);
      await until('frames to go on while paused', async () =>
        (await page.evaluate(() => window.cohortConsole.frames)) > frames + 10);
      check((await lastFrame(page)).t === paused, `simulated time stays at ${paused} s while paused`);
      await page.click('#step');
      await until('one tick', async () => (await lastFrame(page)).t > paused);
      const stepped = (await lastFrame(page)).t;
      check(Math.abs(stepped - paused - 0.1) < 1e-6, `a step is one tick (${paused} -> ${stepped})`);
      await page.click('#resume');
      await until('simulated time to go on', async () => (await lastFrame(page)).t > stepped + 1);
      check(!(await lastFrame(page)).pace.paused, 'the page shows the run going');
    } finally {
      await mlab.stop();
    }
  },

  // Dragging the joystick east turns the team east.
  async 'dragging the joystick east turns the team east'(browser) {
    const mlab = serve(dogleg, ['--realtime=20']);
    try {
      const page = await openConsole(browser, await mlab.url());
      // On the way north (step 2) the team's x stays where it turned.
      await until('the team to head north (step 2)', async () => (await lastFrame(page)).step === 2, 120000);
      await until('the team to leave the bend', async () => (await teamCentre(page))[1] > 250, 120000);
      const [x0] = await teamCentre(page);
      const box = await (await page.$('#joystick')).boundingBox();
      const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      await page.mouse.move(cx + box.width / 2 - 14, cy, { steps: 5 });
      check((await lastReply(page, 'joystick 1 0')).ok, 'the joystick east is carried out');
      await until('the team to go east', async () => (await teamCentre(page))[0] > x0 + 30, 60000);
      await page.mouse.up();
      check((await lastReply(page, 'joystick off')).ok, 'letting go releases the joystick');
    } finally {
      await mlab.stop();
    }
  },

  // Moving the Aggressiveness slider changes the parameters the robots report.
  async 'the Aggressiveness slider changes the robots reported parameters'(browser) {
    const mlab = serve(dogleg, ['--realtime=5']);
    try {
      const page = await openConsole(browser, await mlab.url());
      const key = 'navigation_move_to_goal_gain';
      const reported = () => page.evaluate((k) => window.cohortConsole.reported(k), key);
      await until('the robots to report their parameters', async () => (await reported()).length === 4);
      check((await reported()).every((v) => v === 0.8), `${key} starts at 0.8`);
      await page.$eval('input[data-trait="Aggressiveness"]', (input) => {
        input.value = '1';
        input.dispatchEvent(new Event('input'));
        input.dispatchEvent(new Event('change'));
      });
      check((await lastReply(page, 'personality Aggressiveness 1')).ok, 'the slider is carried out');
      await until(`every robot to report ${key} 1.6`, async () =>
        (await reported()).length === 4 && (await reported()).every((v) => Math.abs(v - 1.6) < 1e-9));
      const shown = await page.$eval('#traits .trait-keys li .reported', (e) => e.textContent);
      check(shown === '1.6', `the page shows what the robots report (${shown})`);
    } finally {
      await mlab.stop();
    }
  },

  // Robot processes whose CDL declares a personality (examples/temperament): the page
  // shows a slider for each trait they report beside the personality file's, the
  // declared one moves what they report, and a file's trait they do not have comes
  // back refused, in the page's log.
  async 'a trait the robots declare gets a slider that moves them, and their refusals show'(browser) {
    const lcm = `udpm://239.255.76.67:${7500 + (process.pid % 200)}?ttl=0`;
    const mlab = new Mlab(['run', '--serve', '127.0.0.1:0', '--realtime=5', '--lcm-url', lcm,
      '--robot', `ROBOT=${process.env.TEMPERAMENT}`, dogleg]);
    try {
      const page = await openConsole(browser, await mlab.url());
      await until('a slider for the trait the robots declare', async () =>
        (await page.$('input[data-trait="Boldness"]')) !== null);
      const titles = await page.$$eval('#traits input[type=range]', (inputs) => inputs.map((i) => i.dataset.trait));
      check(['Aggressiveness', 'Wanderlust', 'Boldness', 'Restlessness'].every((t) => titles.includes(t)),
        `the file's traits and the robots' own, merged by name (${titles})`);
      const key = 'move_to_goal_gain';
      const reported = () => page.evaluate((k) => window.cohortConsole.reported(k), key);
      await until('the robots to report their parameters', async () => (await reported()).length === 4);
      check((await reported()).every((v) => v === 1), `${key} starts at 1`);
      await page.$eval('input[data-trait="Boldness"]', (input) => {
        input.value = '1';
        input.dispatchEvent(new Event('input'));
        input.dispatchEvent(new Event('change'));
      });
      check((await lastReply(page, 'personality Boldness 1')).ok, 'the slider is carried out');
      await until(`every robot to report ${key} 2`, async () =>
        (await reported()).length === 4 && (await reported()).every((v) => Math.abs(v - 2) < 1e-9));
      await until('the page to show where the robots have the slider', async () =>
        (await page.$eval('[data-trait="Boldness"] .trait-reported', (e) => e.textContent)) === 'robots: 1');
      await page.$eval('input[data-trait="Aggressiveness"]', (input) => {
        input.value = '1';
        input.dispatchEvent(new Event('input'));
        input.dispatchEvent(new Event('change'));
      });
      await until('the robots\' refusals in the page\'s log', async () =>
        (await page.$$eval('#events li.log-refused', (items) => items.map((li) => li.textContent)))
          .filter((t) => t.includes('REFUSED: robot') && t.includes('Aggressiveness')).length === 4);
    } finally {
      await mlab.stop();
    }
  },

  // mlab run --robots --serve: robots out there (scouts processes the test starts on a
  // simserver of their own, in real time) move on the page, and a slider reaches them.
  async 'robots out there move on the page and a slider reaches them'(browser) {
    const lcm = `udpm://239.255.76.67:${7300 + (process.pid % 200)}?ttl=0`;
    const personality = path.join(MISSIONS, 'personality_file');
    const script = path.join(tmp, 'out_there');
    fs.writeFileSync(script, [
      'MISSION NAME "Robots out there"',
      `OVERLAY "${path.join(MISSIONS, 'dogleg.ovl')}"`,
      'UNIT <trio> ROBOT ROBOT ROBOT',
      'COMMAND LIST:',
      ' 0. UNIT trio START AA-Staging 0 20',
      ' 1. UNIT trio MOVETO PP-Bend FORMATION Line',
      ' 2. Quit',
      ''].join('\n'));
    const children = [spawn(process.env.SIMSERVER, [path.join(MISSIONS, 'dogleg.ovl'), '--robots', '3', '--start',
      'AA-Staging', '--goal', 'AA-Staging', '--realtime', '--speed-factor', '5', '--max-time', '3000', '--linger',
      '3000', '--lcm-url', lcm, '--quiet'], { stdio: 'ignore' })];
    for (let id = 0; id < 3; ++id)
      children.push(spawn(process.env.SCOUTS, ['--id', String(id), '--lcm-url', lcm, '--realtime', '--seed',
        String(1 + id), '--personality', personality], { stdio: 'ignore' }));
    const mlab = new Mlab(['run', '--robots', '--serve', '127.0.0.1:0', '--lcm-url', lcm, '--personality',
      personality, script]);
    try {
      const page = await openConsole(browser, await mlab.url());
      await until('the three robots on the page', async () => (await lastFrame(page)).robots.length === 3);
      const before = await teamCentre(page);
      await until('the robots to move on the page', async () => {
        const now = await teamCentre(page);
        return Math.hypot(now[0] - before[0], now[1] - before[1]) > 5;
      });
      const key = 'navigation_move_to_goal_gain';
      const reported = () => page.evaluate((k) => window.cohortConsole.reported(k), key);
      await until('the robots to report their parameters', async () => (await reported()).length === 3);
      check((await reported()).every((v) => v === 0.8), `${key} starts at 0.8`);
      await page.$eval('input[data-trait="Aggressiveness"]', (input) => {
        input.value = '1';
        input.dispatchEvent(new Event('input'));
        input.dispatchEvent(new Event('change'));
      });
      check((await lastReply(page, 'personality Aggressiveness 1')).ok, 'the slider is carried out');
      await until(`every robot out there to report ${key} 1.6`, async () =>
        (await reported()).length === 3 && (await reported()).every((v) => Math.abs(v - 1.6) < 1e-9));
    } finally {
      await mlab.stop();
      for (const child of children) child.kill('SIGTERM');
    }
  },

  // mlab watch shows a team that runs elsewhere (robot processes over LCM), and its
  // pause goes to the run, which listens.
  async 'mlab watch shows a running team and forwards its pause to the run'(browser) {
    const lcm = `udpm://239.255.76.67:${7700 + (process.pid % 200)}?ttl=0`;
    const watch = new Mlab(['watch', '127.0.0.1:0', '--lcm-url', lcm]);
    const run = new Mlab(['run', '--listen', '--realtime=10', '--lcm-url', lcm, dogleg]);
    try {
      const page = await openConsole(browser, await watch.url());
      await until('the run\'s description', async () =>
        (await page.evaluate(() => window.cohortConsole.scene.mission)) === 'Dogleg');
      await until('the four robots to move', async () => {
        const f = await lastFrame(page);
        return f.robots.length === 4 && f.t > 2;
      });
      const scene = await page.evaluate(() => window.cohortConsole.scene);
      check(scene.source === 'watch' && scene.steps.length === 6, 'the watch knows the steps from the script');
      await until('the robots to report their FSA state', async () =>
        (await page.evaluate(() => document.querySelector('.robot-state').textContent)) === 'Move');
      await until('the robot processes to report their parameters', async () => {
        const v = await page.evaluate(() => window.cohortConsole.reported('navigation_move_to_goal_gain'));
        return v.length === 4 && v.every((x) => x === 0.8);
      });
      await page.click('#pause');
      check((await lastReply(page, 'pause')).ok, 'the run carries out the pause sent from the watch');
      await sleep(500);  // the states already on their way
      const paused = (await lastFrame(page)).t;
      await sleep(1500);
      check((await lastFrame(page)).t === paused, `simulated time stops at ${paused} s`);
      await page.click('#resume');
      check((await lastReply(page, 'resume')).ok, 'and resume');
    } finally {
      await run.stop();
      await watch.stop();
    }
  },

  // Bound to all addresses with no token given, mlab makes one: without it the page
  // and the WebSocket handshake get 401, and the robots receive nothing.
  async 'without the token the handshake gets 401 and the robots receive nothing'(browser) {
    const log = path.join(tmp, 'run.lcmlog');
    const mlab = new Mlab(['run', '--inproc', '--serve', '0.0.0.0:0', '--realtime=10', '--log', log, dogleg]);
    try {
      const url = new URL(await mlab.url());
      const token = mlab.token();
      check(token && url.searchParams.get('token') === token, 'mlab prints the token it made');
      const port = Number(url.port);
      const status = (headers, target) => new Promise((resolve, reject) => {
        const request = http.request({ host: '127.0.0.1', port, path: target, headers });
        request.on('response', (r) => { resolve(r.statusCode); r.resume(); });
        request.on('upgrade', (r, socket) => { resolve(r.statusCode); socket.destroy(); });
        request.on('error', reject);
        request.end();
      });
      const upgrade = { Connection: 'Upgrade', Upgrade: 'websocket', 'Sec-WebSocket-Version': '13',
        'Sec-WebSocket-Key': 'dGhlIHNhbXBsZSBub25jZQ==' };
      check(await status(upgrade, '/ws') === 401, 'the handshake without the token gets 401');
      check(await status(upgrade, '/ws?token=not-the-token') === 401, 'a wrong token gets 401 too');
      check(await status({}, '/') === 401, 'the page without the token gets 401');
      // In the browser: no page, no socket, no control without it.
      const bare = await browser.newPage();
      const response = await bare.goto(`http://127.0.0.1:${port}/`);
      check(response.status() === 401, 'the browser is refused the page');
      await sleep(1000);
      check(mlab.output.includes('console: refused GET /ws'), 'the refusals are logged');
      // With the token the page loads and may control.
      const page = await openConsole(browser, `http://127.0.0.1:${port}/?token=${token}`);
      check(await page.evaluate(() => window.cohortConsole.scene.control), 'with the token the page may control');
    } finally {
      await mlab.stop();
    }
    const bytes = fs.readFileSync(log).toString('latin1');
    check(bytes.includes('COHORT/MLAB/RUN'), 'the run was logged');
    for (const channel of ['COHORT/MLAB/OPERATOR', 'COHORT/TEAM/', 'COHORT/PARAMS'])
      check(!bytes.includes(channel), `the robots received nothing: no ${channel} in the run's log`);
  },
};

const name = process.argv[2];
const scenario = scenarios[name];
if (!scenario) {
  console.error(`no scenario '${name}'; the scenarios: ${Object.keys(scenarios).join(', ')}`);
  process.exit(2);
}
const browser = await launchBrowser();
let status = 0;
try {
  await scenario(browser);
  console.log(`passed: ${name}`);
} catch (e) {
  console.error(`FAILED: ${name}: ${e.message}`);
  status = 1;
} finally {
  await browser.close();
  fs.rmSync(tmp, { recursive: true, force: true });
}
process.exit(status);
