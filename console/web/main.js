// The Cohort console's page: a live view of a run served by mlab (mlab run --serve,
// mlab watch) and, when this page may control it, the operator's controls. Plain ES
// modules, no third-party code: mlab serves every file (docs/console.md).

import { Connection } from './connection.js';
import { ActionSender } from './actions.js';
import { MapView } from './map.js';
import { Panels } from './panels.js';
import { Controls } from './controls.js';

const map = new MapView(document.getElementById('map'));
const panels = new Panels();
const connectionLabel = document.getElementById('connection');

let controls = null;
const connection = new Connection(onMessage, (state) => {
  connectionLabel.textContent = state;
  connectionLabel.dataset.state = state;
});
const sender = new ActionSender(connection, (text, ok, reason) => {
  controls.reply(text, ok, reason);
  if (!ok) panels.note(`refused: ${text}: ${reason}`, 'refused');
});
controls = new Controls(sender);
document.getElementById('fit').addEventListener('click', () => map.fit());

// What the page knows, for whoever looks (the browser tests read it): the scene, the
// latest frame, how many came, mlab's answers, and what the robots report of a key.
window.cohortConsole = { scene: null, frame: null, frames: 0, replies: [], reported: (key) => controls.values(key) };

function onMessage(m) {
  switch (m.type) {
    case 'scene':
      window.cohortConsole.scene = m;
      map.setScene(m);
      panels.setScene(m);
      controls.setScene(m);
      break;
    case 'trails':
      map.setTrails(m.robots);
      break;
    case 'log':
      for (const e of m.events) panels.addLog(e);
      break;
    case 'reports':
      panels.setReports(m.reports);
      controls.setReports(m.reports);
      break;
    case 'frame':
      window.cohortConsole.frame = m;
      window.cohortConsole.frames += 1;
      map.update(m.robots);
      panels.update(m);
      controls.setReports(m.reports);
      break;
    case 'reply':
      window.cohortConsole.replies.push(m);
      sender.reply(m);
      break;
    default:
      break;
  }
}
