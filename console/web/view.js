// The map's view: world metres to canvas pixels (y up in the world, down on the
// canvas), with zoom at the pointer, drag to pan, and a fit to the mission area.

export class View {
  constructor() {
    this.scale = 1;        // px per m
    this.centre = [0, 0];  // world point at the canvas centre, m
    this.width = 1;        // canvas size, CSS px
    this.height = 1;
    this.fitted = false;   // the user has not moved the view since the last fit
  }

  resize(width, height) {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
  }

  // Shows the box [min, max] whole, with a margin.
  fit(min, max) {
    const w = Math.max(1e-6, max[0] - min[0]);
    const h = Math.max(1e-6, max[1] - min[1]);
    this.scale = 0.94 * Math.min(this.width / w, this.height / h);
    this.centre = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2];
    this.fitted = true;
  }

  toScreen(x, y) {
    return [this.width / 2 + (x - this.centre[0]) * this.scale, this.height / 2 - (y - this.centre[1]) * this.scale];
  }

  toWorld(px, py) {
    return [this.centre[0] + (px - this.width / 2) / this.scale, this.centre[1] - (py - this.height / 2) / this.scale];
  }

  // Zooms by `factor` keeping the world point under (px, py) where it is.
  zoomAt(px, py, factor) {
    const [wx, wy] = this.toWorld(px, py);
    this.scale = Math.min(1e5, Math.max(1e-4, this.scale * factor));
    this.centre = [wx - (px - this.width / 2) / this.scale, wy + (py - this.height / 2) / this.scale];
    this.fitted = false;
  }

  panBy(dx, dy) {
    this.centre = [this.centre[0] - dx / this.scale, this.centre[1] + dy / this.scale];
    this.fitted = false;
  }
}

// Wheel zooms, drag pans, double click fits; + and - zoom at the centre, 0 fits.
export function attachViewControls(canvas, view, onChange, onFit) {
  let drag = null;
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    view.zoomAt(e.clientX - r.left, e.clientY - r.top, Math.exp(-e.deltaY * 0.0015));
    onChange();
  }, { passive: false });
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    view.panBy(e.clientX - drag.x, e.clientY - drag.y);
    drag = { x: e.clientX, y: e.clientY };
    onChange();
  });
  const end = () => { drag = null; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('dblclick', () => onFit());
  canvas.addEventListener('keydown', (e) => {
    if (e.key === '+' || e.key === '=') view.zoomAt(view.width / 2, view.height / 2, 1.25);
    else if (e.key === '-') view.zoomAt(view.width / 2, view.height / 2, 0.8);
    else if (e.key === '0') return onFit();
    else return;
    onChange();
  });
}

// A round length for a scale bar about `target_m` long: 1, 2 or 5 times a power of ten.
export function roundLength(target_m) {
  const p = Math.pow(10, Math.floor(Math.log10(target_m)));
  for (const k of [5, 2, 1]) if (k * p <= target_m) return k * p;
  return p;
}
