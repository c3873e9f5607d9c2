// The console's picture for the README (docs/images/console.png): missions/dogleg
// served in process, photographed on its way north with the joystick pushed north-east.
//
//   MLAB=build/dev/mlab/mlab COHORT_MISSIONS_DIR=missions node tests/console/browser/screenshot.mjs docs/images/console.png

import path from 'node:path';
import { MISSIONS, Mlab, launchBrowser, lastFrame, openConsole, teamCentre, until } from './harness.mjs';

const out = process.argv[2];
const mlab = new Mlab(['run', '--inproc', '--serve', '127.0.0.1:0', '--realtime=40', path.join(MISSIONS, 'dogleg')]);
const browser = await launchBrowser();
try {
  const page = await openConsole(browser, await mlab.url(), 1400, 860);
  await until('the team to head north', async () => (await teamCentre(page))[1] > 330, 120000);
  const box = await (await page.$('#joystick')).boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 40, cy - 25, { steps: 4 });
  await until('the team to go on', async () => (await lastFrame(page)).t > 330, 120000);
  await page.screenshot({ path: out });
  await page.mouse.up();
} finally {
  await browser.close();
  await mlab.stop();
}
