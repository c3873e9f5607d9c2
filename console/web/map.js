// The map: the overlay's control measures, the world's obstacles, walls and objects,
// and the robots with their trails, drawn as mlab's pictures draw them (render/):
// the same colours (the scene's style), tinted areas, circles for passage points,
// trails in the robots' palette colours, a hollow start mark, a filled end mark with
// the heading as a tick, and a cross on a robot that was lost.

import { View, attachViewControls, roundLength } from './view.js';

const MARKER_PX = 4;
const FONT = '12px system-ui, sans-serif';

function centroid(points) {
  let a2 = 0, cx = 0, cy = 0, mx = 0, my = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i];
    const [x1, y1] = points[(i + 1) % points.length];
    const w = x0 * y1 - x1 * y0;
    a2 += w; cx += (x0 + x1) * w; cy += (y0 + y1) * w;
    mx += x0; my += y0;
  }
  mx /= points.length; my /= points.length;
  if (Math.abs(a2) < 1e-12 * Math.max(1, mx * mx + my * my)) return [mx, my];
  return [cx / (3 * a2), cy / (3 * a2)];
}

function rgba(hex, alpha) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${(n >> 16) & 255},${(n >> 8) & 255},${n & 255},${alpha})`;
}

export class MapView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.view = new View();
    this.scene = null;
    this.robots = new Map();   // id -> {x, y, h, alive}
    this.trails = new Map();   // id -> [[x, y], ...]
    this.colour = new Map();   // id -> '#rrggbb'
    this.radius = new Map();   // id -> m
    this.trailStep = 0.25;
    this.dirty = true;
    attachViewControls(canvas, this.view, () => this.invalidate(), () => this.fit());
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  invalidate() {
    if (this.dirty) return;
    this.dirty = true;
    requestAnimationFrame(() => this.draw());
  }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(r.width * dpr));
    this.canvas.height = Math.max(1, Math.round(r.height * dpr));
    this.view.resize(r.width, r.height);
    if (this.view.fitted || !this.scene) this.fit(false);
    this.dirty = false;
    this.invalidate();
  }

  // The mission area, or what the scene holds when it has none.
  extent() {
    const s = this.scene;
    if (!s) return [[0, 0], [1, 1]];
    const [lo, hi] = s.world.area;
    if (hi[0] > lo[0] && hi[1] > lo[1]) return [lo, hi];
    const xs = [], ys = [];
    for (const m of s.measures) for (const [x, y] of m.points) { xs.push(x); ys.push(y); }
    for (const [x, y] of s.world.obstacles) { xs.push(x); ys.push(y); }
    for (const r of this.robots.values()) { xs.push(r.x); ys.push(r.y); }
    if (!xs.length) return [[0, 0], [100, 100]];
    const pad = 10;
    return [[Math.min(...xs) - pad, Math.min(...ys) - pad], [Math.max(...xs) + pad, Math.max(...ys) + pad]];
  }

  fit(redraw = true) {
    const [lo, hi] = this.extent();
    this.view.fit(lo, hi);
    if (redraw) this.invalidate();
  }

  setScene(scene) {
    this.scene = scene;
    this.colour.clear();
    this.radius.clear();
    for (const r of scene.robots) { this.colour.set(r.id, r.colour); this.radius.set(r.id, r.radius); }
    this.robots.clear();
    this.trails.clear();
    const [lo, hi] = this.extent();
    this.trailStep = Math.max(0.25, Math.hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2000);
    this.fit();
  }

  setTrails(trails) {
    this.trails.clear();
    for (const [id, points] of Object.entries(trails)) this.trails.set(Number(id), points.slice());
    this.invalidate();
  }

  // A frame's robots: [id, x, y, heading, alive] each.
  update(robots) {
    for (const [id, x, y, h, alive] of robots) {
      this.robots.set(id, { x, y, h, alive: alive === 1 });
      let trail = this.trails.get(id);
      if (!trail) { trail = []; this.trails.set(id, trail); }
      const last = trail[trail.length - 1];
      if (!last || Math.hypot(last[0] - x, last[1] - y) >= this.trailStep) trail.push([x, y]);
    }
    this.invalidate();
  }

  colourOf(id) {
    return this.colour.get(id) || '#777777';
  }

  draw() {
    this.dirty = false;
    const ctx = this.ctx;
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, this.view.width, this.view.height);
    if (!this.scene) return;
    const labels = [];
    this.drawArea();
    this.drawMeasures(labels);
    this.drawWorld();
    this.drawTrails();
    this.drawRobots();
    ctx.font = FONT;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    for (const l of labels) {
      ctx.fillStyle = 'rgba(255,255,255,0.75)';
      const w = ctx.measureText(l.text).width;
      ctx.fillRect(l.x - 1, l.y - 7, w + 2, 14);
      ctx.fillStyle = l.colour;
      ctx.fillText(l.text, l.x, l.y);
    }
    this.drawScale();
  }

  px(p) { return this.view.toScreen(p[0], p[1]); }
  len(m) { return m * this.view.scale; }

  path(points, closed) {
    const ctx = this.ctx;
    ctx.beginPath();
    points.forEach((p, i) => {
      const [x, y] = this.px(p);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    if (closed) ctx.closePath();
  }

  stroke(colour, width, dashes = []) {
    const ctx = this.ctx;
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.lineCap = 'butt';
    ctx.lineJoin = 'round';
    ctx.setLineDash(dashes);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  drawArea() {
    const [lo, hi] = this.scene.world.area;
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) return;
    this.path([lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]], true);
    this.stroke(this.scene.style.AREA, 1);
  }

  // A point with a size as a circle of that radius, else a small ringed cross; the radius drawn, px.
  pointMark(p, radius, colour) {
    const ctx = this.ctx;
    const [x, y] = this.px(p);
    const r = radius ? this.len(radius) : 0;
    if (r >= MARKER_PX) {
      ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(colour, 0.07); ctx.fill();
      this.stroke(colour, 1.5);
      return r;
    }
    ctx.beginPath(); ctx.arc(x, y, MARKER_PX, 0, 2 * Math.PI);
    this.stroke(colour, 1.5);
    ctx.beginPath();
    ctx.moveTo(x - MARKER_PX - 2, y); ctx.lineTo(x + MARKER_PX + 2, y);
    ctx.moveTo(x, y - MARKER_PX - 2); ctx.lineTo(x, y + MARKER_PX + 2);
    this.stroke(colour, 1);
    return MARKER_PX + 2;
  }

  label(labels, m, text, p, offset, colour) {
    if (m.hidden || !m.name) return;
    const [x, y] = this.px(p);
    labels.push({ text, x: x + offset + 2, y: y - offset - 2, colour });
  }

  drawMeasures(labels) {
    const st = this.scene.style;
    const areas = { AA: st.AA, BP: st.BP, OBJ: st.OBJ, ATK: st.ATK };
    // Tinted areas first, so that lines and marks stay on top of them.
    for (const m of this.scene.measures) {
      if (!m.points.length) continue;
      if (m.kind in areas) this.drawAreaMeasure(labels, m, areas[m.kind]);
      else if (m.kind === 'HALLWAY') this.drawHallway(labels, m);
      else if (m.kind === 'ROOM') {
        if (!this.scene.world.walls.length) { this.path(m.points, true); this.stroke(st.WALL, 3); }
        this.label(labels, m, m.name, centroid(m.points), 0, st.ROOM);
      }
    }
    for (const m of this.scene.measures) {
      if (!m.points.length) continue;
      switch (m.kind) {
        case 'PP': {
          const r = this.pointMark(m.points[0], m.size, st.PP);
          this.label(labels, m, m.name, m.points[0], r * 0.7, st.PP);
          break;
        }
        case 'BOUNDARY': this.drawLine(labels, m, st.BOUNDARY, '', [10, 4, 2, 4], false); break;
        case 'PL': this.drawLine(labels, m, st.LINE, 'PL', [], true); break;
        case 'LDLC': this.drawLine(labels, m, st.LINE, 'LD/LC', [12, 5], true); break;
        case 'AXIS': this.drawAxis(labels, m, st.AXIS); break;
        case 'GAP': this.drawOpening(labels, m, st.GAP, false); break;
        case 'DOOR': this.drawOpening(labels, m, st.DOOR, true); break;
        case 'SP': this.drawStartPoint(labels, m, st.LINE); break;
        default: break;
      }
    }
  }

  drawAreaMeasure(labels, m, colour) {
    const text = `${m.kind} ${m.name}`;
    if (m.points.length >= 3) {
      this.path(m.points, true);
      this.ctx.fillStyle = rgba(colour, 0.10);
      this.ctx.fill();
      this.stroke(colour, 1.5);
      this.label(labels, m, text, centroid(m.points), 0, colour);
    } else if (m.points.length === 2) {
      this.path(m.points, false);
      this.stroke(colour, 2);
      this.label(labels, m, text, m.points[0], 3, colour);
    } else {
      const r = this.pointMark(m.points[0], m.size, colour);
      this.label(labels, m, text, m.points[0], r * 0.7, colour);
    }
  }

  drawLine(labels, m, colour, prefix, dashes, labelAtEnd) {
    if (m.points.length >= 2) { this.path(m.points, false); this.stroke(colour, 2, dashes); }
    else this.pointMark(m.points[0], 0, colour);
    const at = labelAtEnd ? m.points[m.points.length - 1] : m.points[0];
    this.label(labels, m, prefix ? `${prefix} ${m.name}` : m.name, at, 4, colour);
  }

  drawAxis(labels, m, colour) {
    if (m.points.length < 2) return;
    const ctx = this.ctx;
    if (m.size > 0) {
      this.path(m.points, false);
      ctx.strokeStyle = rgba(colour, 0.08);
      ctx.lineWidth = this.len(m.size);
      ctx.stroke();
    }
    const tip = this.px(m.points[m.points.length - 1]);
    const before = this.px(m.points[m.points.length - 2]);
    let ax = tip[0] - before[0], ay = tip[1] - before[1];
    const n = Math.hypot(ax, ay) || 1;
    ax /= n; ay /= n;
    const head = 13;
    ctx.beginPath();
    m.points.slice(0, -1).forEach((p, i) => {
      const [x, y] = this.px(p);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    ctx.lineTo(tip[0] - ax * head * 0.8, tip[1] - ay * head * 0.8);
    this.stroke(colour, 2.5);
    ctx.beginPath();
    ctx.moveTo(tip[0], tip[1]);
    ctx.lineTo(tip[0] - ax * head - ay * head * 0.45, tip[1] - ay * head + ax * head * 0.45);
    ctx.lineTo(tip[0] - ax * head + ay * head * 0.45, tip[1] - ay * head - ax * head * 0.45);
    ctx.closePath();
    ctx.fillStyle = colour;
    ctx.fill();
    this.label(labels, m, `AXIS ${m.name}`, m.points[0], 4, colour);
  }

  drawOpening(labels, m, colour, door) {
    if (m.points.length < 2) return;
    const ctx = this.ctx;
    const a = this.px(m.points[0]), b = this.px(m.points[1]);
    ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    if (door) {
      this.stroke(colour, 4);
    } else {
      this.stroke(colour, 2, [6, 4]);
      let ux = b[0] - a[0], uy = b[1] - a[1];
      const n = Math.hypot(ux, uy) || 1;
      ux /= n; uy /= n;
      const half = Math.max(6, m.size ? this.len(m.size) / 2 : 0);
      ctx.beginPath();
      for (const [x, y] of [a, b]) { ctx.moveTo(x + uy * half, y - ux * half); ctx.lineTo(x - uy * half, y + ux * half); }
      this.stroke(colour, 2.5);
    }
    const mid = [(m.points[0][0] + m.points[1][0]) / 2, (m.points[0][1] + m.points[1][1]) / 2];
    this.label(labels, m, door ? m.name : `GAP ${m.name}`, mid, 5, colour);
  }

  drawHallway(labels, m) {
    const st = this.scene.style;
    if (m.points.length >= 2 && m.size > 0) {
      this.path(m.points, false);
      this.ctx.strokeStyle = rgba(st.HALLWAY, 0.15);
      this.ctx.lineWidth = this.len(m.size);
      this.ctx.stroke();
    }
    if (m.points.length >= 2) { this.path(m.points, false); this.stroke(st.HALLWAY, 1, [3, 3]); }
    this.label(labels, m, m.name, m.points[0], 0, st.ROOM);
  }

  drawStartPoint(labels, m, colour) {
    const ctx = this.ctx;
    if (m.points.length >= 2) { this.path(m.points, false); this.stroke(colour, 1.5); }
    const s = 6;
    ctx.fillStyle = colour;
    for (const p of m.points) {
      const [x, y] = this.px(p);
      ctx.beginPath();
      ctx.moveTo(x, y - s); ctx.lineTo(x + s * 0.87, y + s * 0.5); ctx.lineTo(x - s * 0.87, y + s * 0.5);
      ctx.closePath(); ctx.fill();
    }
    this.label(labels, m, `SP ${m.name}`, m.points[0], s, colour);
  }

  drawWorld() {
    const ctx = this.ctx;
    const st = this.scene.style;
    const w = this.scene.world;
    ctx.fillStyle = st.OBSTACLE;
    for (const [x, y, r] of w.obstacles) {
      const [px, py] = this.view.toScreen(x, y);
      ctx.beginPath(); ctx.arc(px, py, Math.max(1.5, this.len(r)), 0, 2 * Math.PI); ctx.fill();
    }
    ctx.strokeStyle = st.WALL;
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    ctx.beginPath();
    for (const [ax, ay, bx, by] of w.walls) {
      const a = this.view.toScreen(ax, ay), b = this.view.toScreen(bx, by);
      ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    }
    ctx.stroke();
    // Without a world (no walls, no obstacles, no objects) the overlay's own statics.
    const statics = !w.obstacles.length && !w.walls.length && !w.objects.length;
    const objects = w.objects.map((o) => ({ at: o.at, radius: o.radius, colour: o.colour, container: o.container }));
    if (statics) {
      for (const m of this.scene.measures) {
        if (!m.points.length) continue;
        if (m.kind === 'OBSTACLE') {
          const [px, py] = this.px(m.points[0]);
          ctx.fillStyle = st.OBSTACLE;
          ctx.beginPath(); ctx.arc(px, py, Math.max(1.5, this.len(m.size || 0)), 0, 2 * Math.PI); ctx.fill();
        } else if (m.kind === 'WALL' && m.points.length >= 2) {
          this.path(m.points, false); this.stroke(st.WALL, 3);
        } else if (m.colour) {
          objects.push({ at: m.points[0], radius: m.size || 0, colour: m.colour, container: m.container });
        }
      }
    }
    for (const o of objects) {
      const [px, py] = this.px(o.at);
      ctx.beginPath(); ctx.arc(px, py, Math.max(3, this.len(o.radius)), 0, 2 * Math.PI);
      ctx.fillStyle = o.colour; ctx.fill();
      ctx.strokeStyle = st.OBJECT_OUTLINE; ctx.lineWidth = o.container ? 2 : 1; ctx.stroke();
    }
  }

  markRadius(id) {
    return Math.max(5, this.len(this.radius.get(id) || 0.5));
  }

  drawTrails() {
    const ctx = this.ctx;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const [id, trail] of this.trails) {
      if (trail.length < 2) continue;
      ctx.beginPath();
      let last = null;
      trail.forEach((p, i) => {
        const q = this.px(p);
        if (i === 0) { ctx.moveTo(q[0], q[1]); last = q; return; }
        if (i < trail.length - 1 && (q[0] - last[0]) ** 2 + (q[1] - last[1]) ** 2 < 0.25) return;
        ctx.lineTo(q[0], q[1]);
        last = q;
      });
      ctx.strokeStyle = this.colourOf(id);
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    // Hollow start marks.
    for (const [id, trail] of this.trails) {
      if (!trail.length) continue;
      const [x, y] = this.px(trail[0]);
      ctx.beginPath(); ctx.arc(x, y, this.markRadius(id), 0, 2 * Math.PI);
      ctx.fillStyle = '#ffffff'; ctx.fill();
      ctx.strokeStyle = this.colourOf(id); ctx.lineWidth = 2; ctx.stroke();
    }
  }

  drawRobots() {
    const ctx = this.ctx;
    const outline = this.scene.style.MARK_OUTLINE;
    for (const [id, r] of this.robots) {
      const [x, y] = this.view.toScreen(r.x, r.y);
      const rad = this.markRadius(id);
      ctx.beginPath(); ctx.arc(x, y, rad, 0, 2 * Math.PI);
      ctx.fillStyle = this.colourOf(id); ctx.fill();
      ctx.strokeStyle = outline; ctx.lineWidth = 1; ctx.stroke();
      const reach = rad + Math.max(6, 0.8 * rad);
      ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + Math.cos(r.h) * reach, y - Math.sin(r.h) * reach);
      ctx.lineWidth = 2; ctx.lineCap = 'round'; ctx.stroke();
      if (!r.alive) {
        const c = 1.3 * rad;
        ctx.beginPath();
        ctx.moveTo(x - c, y - c); ctx.lineTo(x + c, y + c);
        ctx.moveTo(x - c, y + c); ctx.lineTo(x + c, y - c);
        ctx.lineWidth = 2.5; ctx.stroke();
      }
    }
  }

  drawScale() {
    const target = 120 / this.view.scale;
    const m = roundLength(target);
    const px = m * this.view.scale;
    const ctx = this.ctx;
    const x = 12, y = this.view.height - 12;
    ctx.strokeStyle = '#222'; ctx.lineWidth = 2; ctx.lineCap = 'butt';
    ctx.beginPath(); ctx.moveTo(x, y - 5); ctx.lineTo(x, y); ctx.lineTo(x + px, y); ctx.lineTo(x + px, y - 5); ctx.stroke();
    ctx.fillStyle = '#222'; ctx.font = FONT; ctx.textBaseline = 'middle'; ctx.textAlign = 'left';
    ctx.fillText(m >= 1000 ? `${m / 1000} km` : `${m} m`, x + px + 6, y - 3);
  }
}
