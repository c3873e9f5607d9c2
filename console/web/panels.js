// The panels beside the map: the clock, pace and status in the bar; the mission's
// steps with the current one highlighted; each robot's FSA state and the behaviors
// that state runs with their gains; the run's log.

const MAX_LOG_LINES = 300;

function element(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

export class Panels {
  constructor() {
    this.mission = document.getElementById('mission');
    this.clock = document.getElementById('clock');
    this.pace = document.getElementById('pace');
    this.status = document.getElementById('status');
    this.stepsList = document.getElementById('steps');
    this.robotsBox = document.getElementById('robots');
    this.log = document.getElementById('events');
    this.steps = [];          // {li, state}
    this.rows = new Map();    // robot id -> {row, state, behaviors, lost}
    this.names = new Map();   // robot id -> name
    this.current = -1;
  }

  setScene(scene) {
    this.mission.textContent = scene.mission || scene.scenario || scene.script || 'mission';
    document.title = `${this.mission.textContent} · Cohort console`;
    this.stepsList.replaceChildren();
    this.steps = scene.steps.map((s, i) => {
      const li = element('li', 'step');
      li.dataset.index = i;
      li.append(element('span', 'step-label', s.label), element('span', 'step-text', s.text));
      this.stepsList.append(li);
      return { li, state: '' };
    });
    this.current = -1;
    this.robotsBox.replaceChildren();
    this.rows.clear();
    this.names.clear();
    for (const r of scene.robots) {
      this.names.set(r.id, r.name);
      const row = element('div', 'robot');
      row.dataset.id = r.id;
      const head = element('div', 'robot-head');
      const swatch = element('span', 'swatch');
      swatch.style.background = r.colour;
      const state = element('span', 'robot-state', '—');
      const lost = element('span', 'robot-lost', '');
      head.append(swatch, element('span', 'robot-name', r.name), lost, state);
      const behaviors = element('ul', 'behaviors');
      row.append(head, behaviors);
      this.robotsBox.append(row);
      this.rows.set(r.id, { row, state, behaviors, lost, alive: true });
    }
  }

  setStepState(index, state) {
    const s = this.steps[index];
    if (!s || s.state === state) return;
    s.li.classList.remove('current', 'done', 'failed');
    if (state) s.li.classList.add(state);
    s.state = state;
  }

  update(frame) {
    this.clock.textContent = `t = ${frame.t.toFixed(1)} s`;
    const p = frame.pace;
    let pace;
    if (p.paused) pace = 'paused';
    else if (!p.paced) pace = `×${p.measured.toFixed(2)}`;
    else if (p.target > 0) pace = `×${p.measured.toFixed(2)} (real time ×${p.target})`;
    else pace = `×${p.measured.toFixed(1)} (as fast as it goes)`;
    this.pace.textContent = pace;
    this.pace.classList.toggle('paused', p.paused);
    this.status.textContent = frame.status;
    this.status.dataset.status = frame.status;
    document.body.classList.toggle('paused', p.paused);

    for (const e of frame.events) {
      if (e.kind === 'step_done') this.setStepState(e.step, 'done');
      if (e.kind === 'step_failed') this.setStepState(e.step, 'failed');
      this.addLog(e);
    }
    // Steps before the current one are over (done, unless one failed).
    if (frame.step !== this.current) {
      this.current = frame.step;
      this.steps.forEach((s, i) => {
        if (frame.step >= 0 && i < frame.step && s.state !== 'failed') this.setStepState(i, 'done');
      });
      const cur = this.steps[frame.step];
      if (cur) {
        this.setStepState(frame.step, 'current');
        const list = this.stepsList;
        const top = cur.li.offsetTop - list.offsetTop;
        if (top < list.scrollTop || top + cur.li.offsetHeight > list.scrollTop + list.clientHeight)
          list.scrollTop = top - list.clientHeight / 3;
      }
    }
    // A completed mission did every step; a failed one failed at the step it was on.
    if (frame.status === 'completed') this.steps.forEach((s, i) => { if (s.state !== 'failed') this.setStepState(i, 'done'); });
    for (const [id, , , , alive] of frame.robots) {
      const r = this.rows.get(id);
      if (!r || r.alive === (alive === 1)) continue;
      r.alive = alive === 1;
      r.lost.textContent = r.alive ? '' : 'lost';
      r.row.classList.toggle('is-lost', !r.alive);
    }
    this.setReports(frame.reports);
  }

  setReports(reports) {
    for (const rep of reports) {
      const r = this.rows.get(rep.id);
      if (!r) continue;
      r.state.textContent = rep.state || (rep.reported ? 'no FSA' : '—');
      const max = Math.max(1e-9, ...rep.behaviors.map(([, g]) => Math.abs(g)));
      r.behaviors.replaceChildren(...rep.behaviors.map(([name, gain]) => {
        const li = element('li', 'behavior');
        const bar = element('span', 'gain-bar');
        bar.style.width = `${Math.round((40 * Math.abs(gain)) / max)}px`;
        li.append(element('span', 'behavior-name', name), bar, element('span', 'gain', String(gain)));
        return li;
      }));
    }
  }

  addLog(e) {
    const li = element('li', `log-${e.kind}`, e.text);
    this.log.append(li);
    while (this.log.childElementCount > MAX_LOG_LINES) this.log.firstElementChild.remove();
    this.log.scrollTop = this.log.scrollHeight;
  }

  note(text, kind = 'note') {
    this.addLog({ kind, text });
  }
}
