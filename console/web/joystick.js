// The joystick: drag the knob, or hold the arrow keys (or W A S D) while it has
// focus. Its vector (east, north), of length at most 1, goes out while it is held,
// at most every `period_ms` and only when it has moved; letting go sends zero.

const KEYS = {
  ArrowUp: [0, 1], KeyW: [0, 1],
  ArrowDown: [0, -1], KeyS: [0, -1],
  ArrowLeft: [-1, 0], KeyA: [-1, 0],
  ArrowRight: [1, 0], KeyD: [1, 0],
};

export class Joystick {
  // onPush(east, north) while held; onRelease() when let go.
  constructor(canvas, onPush, onRelease, period_ms = 200) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onPush = onPush;
    this.onRelease = onRelease;
    this.period_ms = period_ms;
    this.vector = [0, 0];
    this.held = false;
    this.sent = null;
    this.timer = null;
    this.keys = new Set();

    canvas.addEventListener('pointerdown', (e) => {
      canvas.setPointerCapture(e.pointerId);
      canvas.focus();
      this.hold(this.fromPointer(e));
    });
    canvas.addEventListener('pointermove', (e) => { if (this.held && !this.keys.size) this.hold(this.fromPointer(e)); });
    canvas.addEventListener('pointerup', () => this.release());
    canvas.addEventListener('pointercancel', () => this.release());
    canvas.addEventListener('keydown', (e) => {
      if (!(e.code in KEYS)) return;
      e.preventDefault();
      this.keys.add(e.code);
      this.hold(this.fromKeys());
    });
    canvas.addEventListener('keyup', (e) => {
      if (!(e.code in KEYS)) return;
      this.keys.delete(e.code);
      if (this.keys.size) this.hold(this.fromKeys());
      else this.release();
    });
    canvas.addEventListener('blur', () => { this.keys.clear(); if (this.held) this.release(); });
    this.draw();
  }

  radius() { return this.canvas.width / 2 - 14; }

  fromPointer(e) {
    const r = this.canvas.getBoundingClientRect();
    const sx = this.canvas.width / r.width;
    const dx = (e.clientX - r.left) * sx - this.canvas.width / 2;
    const dy = (e.clientY - r.top) * sx - this.canvas.height / 2;
    return this.clamp([dx / this.radius(), -dy / this.radius()]);
  }

  fromKeys() {
    let e = 0, n = 0;
    for (const k of this.keys) { e += KEYS[k][0]; n += KEYS[k][1]; }
    return this.clamp([e, n]);
  }

  clamp([e, n]) {
    const m = Math.hypot(e, n);
    return m > 1 ? [e / m, n / m] : [e, n];
  }

  hold(vector) {
    this.vector = vector;
    this.held = true;
    this.draw();
    if (!this.timer) {
      this.flush();
      this.timer = setInterval(() => this.flush(), this.period_ms);
    }
  }

  flush() {
    const [e, n] = this.vector;
    if (this.sent && Math.hypot(e - this.sent[0], n - this.sent[1]) < 0.02) return;
    this.sent = [e, n];
    this.onPush(e, n);
  }

  release() {
    if (!this.held) return;
    this.held = false;
    clearInterval(this.timer);
    this.timer = null;
    this.vector = [0, 0];
    this.sent = null;
    this.draw();
    this.onRelease();
  }

  draw() {
    const ctx = this.ctx, w = this.canvas.width, c = w / 2, r = this.radius();
    ctx.clearRect(0, 0, w, w);
    ctx.beginPath(); ctx.arc(c, c, r, 0, 2 * Math.PI);
    ctx.fillStyle = '#f3f5f8'; ctx.fill();
    ctx.strokeStyle = '#8a94a6'; ctx.lineWidth = 1.5; ctx.stroke();
    ctx.strokeStyle = '#c8ced8'; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(c - r, c); ctx.lineTo(c + r, c); ctx.moveTo(c, c - r); ctx.lineTo(c, c + r); ctx.stroke();
    ctx.fillStyle = '#5b6475'; ctx.font = '11px system-ui, sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    ctx.fillText('N', c, 7); ctx.fillText('S', c, w - 7); ctx.fillText('W', 7, c); ctx.fillText('E', w - 7, c);
    const [e, n] = this.vector;
    const kx = c + e * r, ky = c - n * r;
    if (this.held) {
      ctx.beginPath(); ctx.moveTo(c, c); ctx.lineTo(kx, ky);
      ctx.strokeStyle = '#1f5fbf'; ctx.lineWidth = 3; ctx.stroke();
    }
    ctx.beginPath(); ctx.arc(kx, ky, 13, 0, 2 * Math.PI);
    ctx.fillStyle = this.held ? '#1f5fbf' : '#5b6475'; ctx.fill();
  }
}
