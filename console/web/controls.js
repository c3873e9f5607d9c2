// The operator's controls (shown when the console takes controls from this page):
// pause, single step and resume; the joystick for the whole team or one unit;
// "continue"; a slider for each personality trait (the run's personality file's, and
// those the robots report they declare, merged by title); each parameter on its own.
// What the robots report back is shown beside each.

import * as act from './actions.js';
import { Joystick } from './joystick.js';

function element(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

// "0.8" when every robot reports the same, "0.8–1.2" otherwise, "—" when none does.
function reported(values) {
  if (!values.length) return '—';
  const lo = Math.min(...values), hi = Math.max(...values);
  const f = (x) => String(Number(x.toPrecision(4)));
  return lo === hi ? f(lo) : `${f(lo)}–${f(hi)}`;
}

export class Controls {
  constructor(sender) {
    this.sender = sender;
    this.scene = null;
    this.parameters = new Map();  // robot id -> {key: value}
    this.traits = new Map();      // robot id -> [{title, position, keys}]
    this.traitRows = [];
    this.paramRows = new Map();   // key -> {value, input}
    this.replies = document.getElementById('replies');
    this.target = document.getElementById('joystick-target');
    this.readout = document.getElementById('joystick-readout');
    this.paramRobot = document.getElementById('param-robot');

    document.getElementById('pause').addEventListener('click', () => sender.send('pause'));
    document.getElementById('step').addEventListener('click', () => sender.send('step'));
    document.getElementById('resume').addEventListener('click', () => sender.send('resume'));
    document.getElementById('continue').addEventListener('click', () => sender.send('continue'));
    this.compass = document.getElementById('joystick-compass');
    this.joystick = new Joystick(document.getElementById('joystick'),
      (e, n) => {
        const text = this.compass.checked ? act.joystickHeading(e, n, this.target.value) : act.joystick(e, n, this.target.value);
        this.readout.textContent = this.compass.checked ? text.replace(/^joystick | unit .*$/g, '')
          : `east ${act.number(e, 2)}, north ${act.number(n, 2)}`;
        sender.send(text);
      },
      () => {
        this.readout.textContent = 'released';
        sender.send(act.joystickOff(this.target.value));
      });
    this.target.addEventListener('change', () => this.joystick.release());
  }

  setScene(scene) {
    this.scene = scene;
    document.body.classList.toggle('may-control', scene.control);
    document.body.classList.toggle('paced', scene.pacing);
    this.target.replaceChildren(new Option('whole team', ''), ...scene.units.map((u) => new Option(`unit ${u}`, u)));
    this.paramRobot.replaceChildren(new Option('every robot', ''),
      ...scene.robots.map((r) => new Option(`${r.name} (robot ${r.id})`, String(r.id))));
    this.parameters.clear();
    this.traits.clear();
    this.buildTraits(scene.traits);
    this.buildParameters(scene.parameters.map((p) => p.key));
  }

  // The scene's traits, then those the robots report that it does not have, each
  // title once (case-insensitively) with every key any of them moves.
  mergedTraits() {
    const byTitle = new Map();
    const add = (title, keys) => {
      const id = title.toLowerCase();
      if (!byTitle.has(id)) byTitle.set(id, { title, keys: [] });
      const t = byTitle.get(id);
      for (const k of keys) if (!t.keys.includes(k)) t.keys.push(k);
    };
    for (const t of this.scene.traits) add(t.title, t.keys);
    for (const ts of this.traits.values()) for (const t of ts) add(t.title, t.keys);
    return [...byTitle.values()];
  }

  buildTraits(traits) {
    const box = document.getElementById('traits');
    box.replaceChildren();
    this.traitRows = traits.map((t) => {
      const row = element('div', 'trait');
      row.dataset.trait = t.title;
      const label = element('label', 'trait-title', t.title);
      const input = element('input');
      Object.assign(input, { type: 'range', min: '0', max: '1', step: '0.01', value: '0.5' });
      input.dataset.trait = t.title;
      const value = element('span', 'trait-value', '0.5');
      const position = element('span', 'trait-reported', '');
      position.title = 'where the robots report the slider';
      const keys = element('ul', 'trait-keys');
      const keyRows = t.keys.map((k) => {
        const li = element('li', '', '');
        li.append(element('span', 'key', k), element('span', 'reported', '—'));
        keys.append(li);
        return { key: k, reported: li.lastChild };
      });
      let timer = null;
      let moved = false;
      const send = () => { timer = null; this.sender.send(act.personality(t.title, input.value)); };
      input.addEventListener('input', () => {
        moved = true;
        value.textContent = input.value;
        if (!timer) timer = setTimeout(send, 250);
      });
      input.addEventListener('change', () => { clearTimeout(timer); send(); });
      label.append(input, value, position);
      row.append(label, keys);
      box.append(row);
      // Until the operator moves it, the slider stands where the robots say it is.
      const show = (positions) => {
        position.textContent = positions.length ? `robots: ${reported(positions)}` : '';
        if (!moved && positions.length) { input.value = String(positions[0]); value.textContent = input.value; }
      };
      return { title: t.title.toLowerCase(), keyRows, show };
    });
  }

  buildParameters(keys) {
    const table = document.getElementById('parameters');
    table.replaceChildren();
    this.paramRows.clear();
    const info = new Map(this.scene.parameters.map((p) => [p.key, p]));
    for (const key of [...keys].sort()) {
      const p = info.get(key);
      const row = element('tr');
      row.dataset.key = key;
      const name = element('td', 'key', key);
      if (p && p.description) name.title = p.description;
      const value = element('td', 'reported', '—');
      const input = element('input');
      Object.assign(input, { type: 'number', step: 'any' });
      if (p) { input.min = p.min; input.max = p.max; input.title = `${p.min} to ${p.max} ${p.units}`; }
      const set = element('button', '', 'Set');
      const apply = () => {
        if (input.value === '') return;
        this.sender.send(act.param(key, input.value, this.paramRobot.value));
      };
      set.addEventListener('click', apply);
      input.addEventListener('keydown', (e) => { if (e.key === 'Enter') apply(); });
      const cell = element('td');
      cell.append(input, set);
      row.append(name, value, cell);
      table.append(row);
      this.paramRows.set(key, { value });
    }
  }

  // What every robot reports for `key` (those that report it).
  values(key) {
    const v = [];
    for (const ps of this.parameters.values()) if (key in ps) v.push(ps[key]);
    return v;
  }

  // Where the robots that have trait `title` report its slider.
  positions(title) {
    const v = [];
    for (const ts of this.traits.values())
      for (const t of ts) if (t.title.toLowerCase() === title) v.push(t.position);
    return v;
  }

  // Reports carry each robot's parameters and traits: the values shown are what robots report.
  setReports(reports) {
    let fresh = false;
    let freshTraits = false;
    for (const r of reports) {
      if (r.traits && r.traits.length) {
        this.traits.set(r.id, r.traits);
        const shown = new Set(this.traitRows.map((t) => t.title));
        for (const t of r.traits) if (!shown.has(t.title.toLowerCase())) freshTraits = true;
      }
      if (!r.parameters || !Object.keys(r.parameters).length) continue;
      this.parameters.set(r.id, r.parameters);
      for (const k of Object.keys(r.parameters)) if (!this.paramRows.has(k)) fresh = true;
    }
    if (fresh) {
      const keys = new Set(this.scene.parameters.map((p) => p.key));
      for (const ps of this.parameters.values()) for (const k of Object.keys(ps)) keys.add(k);
      this.buildParameters(keys);
    }
    if (freshTraits) this.buildTraits(this.mergedTraits());
    for (const t of this.traitRows) {
      for (const k of t.keyRows) k.reported.textContent = reported(this.values(k.key));
      t.show(this.positions(t.title));
    }
    for (const [key, row] of this.paramRows) row.value.textContent = reported(this.values(key));
  }

  reply(text, ok, reason) {
    const li = element('li', ok ? 'ok' : 'refused', ok ? text : `${text}: refused: ${reason}`);
    this.replies.prepend(li);
    while (this.replies.childElementCount > 12) this.replies.lastElementChild.remove();
  }
}
