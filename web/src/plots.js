// Time-history plots (uPlot). Each plot group names the channels it wants; the channels present
// are drawn (one plot per unit, so every y axis carries one unit, read off the column suffix),
// the groups with none present are listed as "not in this run". All plots share one cursor
// (hover values in the legend, drag to zoom, double-click to reset) and a time marker that follows
// the 3D view's time slider; a click on a plot moves the time slider there.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { el } from './dom.js';
import { unitOf, baseName, formatNumber } from './data.js';

const kPalette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];
const kSegments = ['pelvis', 'chest', 'neck', 'head', 'upper_arm_l', 'upper_arm_r', 'forearm_l', 'forearm_r',
  'thigh_l', 'thigh_r', 'leg_l', 'leg_r'];

function listed(...names) { return (ch) => names.filter((n) => ch.col.has(n)); }
function matching(re, exclude = () => false) { return (ch) => ch.names.filter((n) => n !== 'time_s' && re.test(n) && !exclude(n)); }
function accel(seg) { return listed(`${seg}_ax_g`, `${seg}_ay_g`, `${seg}_az_g`, `${seg}_ar_g`); }

const kCushionNames = ['pan_normal_N', 'pan_friction_N', 'back_normal_N', 'back_friction_N', 'floor_normal_N', 'floor_friction_N'];

// The plot groups, in page order. `expect` names what a full run writes, for the "not in this
// run" note.
const kGroups = [
  { id: 'pulse', title: 'Crash pulse (aircraft acceleration)', pick: listed('aircraft_ax_g', 'aircraft_ay_g', 'aircraft_az_g', 'aircraft_pulse_g'), expect: 'aircraft_ax_g …' },
  { id: 'aircraft_velocity', title: 'Aircraft velocity', pick: listed('aircraft_vx_m_s', 'aircraft_vy_m_s', 'aircraft_vz_m_s'), expect: 'aircraft_vx_m_s …' },
  { id: 'aircraft_attitude', title: 'Aircraft attitude', pick: listed('aircraft_roll_deg', 'aircraft_pitch_deg', 'aircraft_yaw_deg'), expect: 'aircraft_roll_deg …' },
  { id: 'head_accel', title: 'Head acceleration (segment axes, SAE J211)', pick: accel('head'), hic: true, expect: 'head_ax_g …' },
  { id: 'chest_accel', title: 'Chest acceleration (segment axes, SAE J211)', pick: accel('chest'), expect: 'chest_ax_g …' },
  { id: 'pelvis_accel', title: 'Pelvis acceleration (segment axes, SAE J211)', pick: accel('pelvis'), expect: 'pelvis_ax_g …' },
  { id: 'belts', title: 'Belt tensions', pick: matching(/_tension_N$/), expect: 'lap_left_tension_N …' },
  { id: 'belt_loads', title: 'Belt loads on pelvis and chest (resultant normal)', pick: listed('pelvis_belt_load_N', 'chest_belt_load_N'), expect: 'pelvis_belt_load_N, chest_belt_load_N' },
  { id: 'submarining', title: 'Lap belt position and submarining', pick: listed('lap_above_asis_m', 'submarining_1'), expect: 'lap_above_asis_m, submarining_1' },
  { id: 'cushions', title: 'Cushion and floor loads', pick: listed(...kCushionNames), expect: 'pan_normal_N …' },
  { id: 'lumbar', title: 'Lumbar load', pick: matching(/^lumbar_[fm][xyz]_(N|N_m)$/), lumbarLimit: true, expect: 'lumbar_fz_N …' },
  { id: 'neck', title: 'Upper neck load', pick: matching(/^neck_upper_[fm][xyz]_(N|N_m)$/), expect: 'neck_upper_fz_N …' },
  { id: 'femur', title: 'Femur axial load', pick: matching(/^femur_[lr]_f[xyz]_N$/), expect: 'femur_l_fz_N …' },
  { id: 'joint_angles', title: 'Joint rotation from the initial posture', computed: 'joints', expect: 'segment quaternions and model joints' },
  { id: 'segment_pitch', title: 'Segment pitch (aircraft axes)', pick: (ch) => kSegments.map((s) => `${s}_pitch_deg`).filter((n) => ch.col.has(n)), expect: 'pelvis_pitch_deg …' },
  // The deformable seat's channels (docs/report.md): drawn whenever a run writes them, whatever
  // its nodes and attachments are called; absent otherwise.
  { id: 'seat_ea', title: 'Seat energy absorber', pick: matching(/^(seat_)?ea_.+/), expect: 'ea_stroke_m, ea_load_N, ea_energy_J' },
  { id: 'seat_deflection', title: 'Seat deflections', pick: matching(/^seat_.+_m$/, (n) => n === 'seat_ea_stroke_m'), expect: 'seat_<node>_d{x,y,z}_m' },
  { id: 'floor_reactions', title: 'Floor reactions', pick: matching(/^floor_.+_(N|N_m)$/, (n) => kCushionNames.includes(n)), expect: 'floor_reaction_<n>_{F,M}{x,y,z}_{N,N_m}' },
];

// Relative rotation angle (deg) of each model joint, child relative to parent, measured from the
// first output row: angle of (qp0⁻¹ qc0)⁻¹ (qp⁻¹ qc) = 2 acos |w|.
function jointRotations(ch, model) {
  const out = [];
  const q = (seg, i) => {
    const w = ch.col.get(`${seg}_qw_1`); const x = ch.col.get(`${seg}_qx_1`);
    const y = ch.col.get(`${seg}_qy_1`); const z = ch.col.get(`${seg}_qz_1`);
    if (!w || !x || !y || !z || w[i] === null) return null;
    return [w[i], x[i], y[i], z[i]];
  };
  const conjMul = (a, b) => [ // conj(a) * b
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3],
    a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2],
    a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1],
    a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0],
  ];
  for (const j of model.joints ?? []) {
    if (!q(j.parent, 0) || !q(j.child, 0)) continue;
    const r0 = conjMul(q(j.parent, 0), q(j.child, 0));
    const values = new Array(ch.rows);
    for (let i = 0; i < ch.rows; ++i) {
      const p = q(j.parent, i); const c = q(j.child, i);
      if (!p || !c) { values[i] = null; continue; }
      const d = conjMul(r0, conjMul(p, c));
      const n = Math.hypot(d[0], d[1], d[2], d[3]);
      values[i] = (2 * Math.acos(Math.min(1, Math.abs(d[0]) / n)) * 180) / Math.PI;
    }
    out.push({ name: `${j.name}_rotation_deg`, label: j.name, values });
  }
  return out;
}

// The lumbar compression limit the C++ side embeds (src/report/rule_checks.cpp): the limit of
// the run's lumbar check row, else the 14 CFR 25.562 value of seatsim's certification table as
// a reference line (the 1,500 lbf of criteria.md §4.3, the same in Parts 23, 25, 27 and 29).
function lumbarLimit(limits) {
  const l = limits?.lumbar_compression;
  if (!l || typeof l.limit_N !== 'number') return null;
  return { value: l.limit_N, paragraph: l.paragraph ?? '', reference: !l.from_checks };
}

// Draws the HIC window (hic_t1_s .. hic_t2_s) as a shaded band under the curves.
function hicBandHook(t1, t2, hic) {
  return (u) => {
    const x1 = u.valToPos(t1, 'x', true); const x2 = u.valToPos(t2, 'x', true);
    const { top, height, left, width } = u.bbox;
    const a = Math.max(left, Math.min(x1, x2)); const b = Math.min(left + width, Math.max(x1, x2));
    if (b <= a) return;
    u.ctx.save();
    u.ctx.fillStyle = 'rgba(255, 170, 0, 0.18)';
    u.ctx.fillRect(a, top, b - a, height);
    u.ctx.fillStyle = 'rgba(150, 90, 0, 0.9)';
    u.ctx.textAlign = 'left'; // uPlot leaves the axes' alignment on the context
    u.ctx.textBaseline = 'alphabetic';
    u.ctx.font = `${Math.round(11 * devicePixelRatio)}px sans-serif`;
    u.ctx.fillText(`HIC window ${formatNumber(t1)}–${formatNumber(t2)} s${hic !== undefined ? `, HIC ${formatNumber(hic)}` : ''}`, a + 4, top + 14 * devicePixelRatio);
    u.ctx.restore();
  };
}

// Draws the lumbar compression limit: compression is negative Fz (SAE J211 sign convention,
// tension positive), so the line sits at -limit.
function limitLineHook(limit) {
  return (u) => {
    const y = u.valToPos(-limit.value, 'y', true);
    const { left, width, top, height } = u.bbox;
    if (y < top || y > top + height) return;
    u.ctx.save();
    u.ctx.strokeStyle = '#c00';
    u.ctx.setLineDash([8, 5]);
    u.ctx.lineWidth = 1.5 * devicePixelRatio;
    u.ctx.beginPath(); u.ctx.moveTo(left, y); u.ctx.lineTo(left + width, y); u.ctx.stroke();
    u.ctx.fillStyle = '#c00';
    u.ctx.textAlign = 'left';
    u.ctx.textBaseline = 'alphabetic';
    u.ctx.font = `${Math.round(11 * devicePixelRatio)}px sans-serif`;
    u.ctx.fillText(`compression limit ${formatNumber(limit.value)} N (${limit.paragraph}${limit.reference ? '; reference, run not checked' : ''})`, left + 6, y - 4 * devicePixelRatio);
    u.ctx.restore();
  };
}

export class Plots {
  constructor(ch, summary, model, limits, onPickTime) {
    this.ch = ch;
    this.summary = summary;
    this.limits = limits;
    this.model = model;
    this.onPickTime = onPickTime;
    this.plots = []; // {title, unit, names, u, marker}
    this.time = ch.col.get('time_s');
    this.sync = uPlot.sync('seatsim');
  }

  // Builds every plot into `container`; returns the groups that had no channel.
  build(container) {
    const missing = [];
    const used = new Set(['time_s']);
    for (const g of kGroups) {
      let series;
      if (g.computed === 'joints') {
        series = jointRotations(this.ch, this.model);
      } else {
        series = g.pick(this.ch).map((n) => ({ name: n, label: baseName(n), values: this.ch.col.get(n) }));
      }
      series.forEach((s) => used.add(s.name));
      if (!series.length) { missing.push(g); continue; }
      // One plot per unit so that each y axis has one unit.
      const byUnit = new Map();
      for (const s of series) {
        const u = unitOf(s.name).unit;
        if (!byUnit.has(u)) byUnit.set(u, []);
        byUnit.get(u).push(s);
      }
      for (const [unit, list] of byUnit) {
        const title = byUnit.size > 1 ? `${g.title} (${unit})` : g.title;
        this.addPlot(container, { id: byUnit.size > 1 ? `${g.id}_${unitOf(list[0].name).suffix.slice(1)}` : g.id, title, unit, series: list, group: g });
      }
    }
    this.addExplorer(container, used);
    if (missing.length) {
      container.appendChild(el('div', { class: 'card missing', id: 'plots-missing' }, [
        el('h3', { text: 'Not in this run' }),
        el('ul', {}, missing.map((g) => el('li', { text: `${g.title}: no ${g.expect} channels` }))),
      ]));
    }
    return missing;
  }

  addPlot(container, spec) {
    const box = el('div', { class: 'plot card', 'data-plot-id': spec.id });
    box.appendChild(el('h3', { text: spec.title }));
    const holder = el('div', { class: 'plot-holder' });
    box.appendChild(holder);
    container.appendChild(box);
    return this.makePlot(holder, box, spec);
  }

  // Creates the uPlot chart of `series` (all in `unit`) inside `holder`.
  makePlot(holder, box, { id, title, unit, series, group }) {
    const hooks = { drawClear: [], draw: [] };
    let yRange;
    if (group?.hic) {
      const inj = this.summary.injury ?? {};
      if (typeof inj.hic_t1_s === 'number' && typeof inj.hic_t2_s === 'number') {
        hooks.drawClear.push(hicBandHook(inj.hic_t1_s, inj.hic_t2_s, inj.hic));
      }
    }
    if (group?.lumbarLimit && unit === 'N') {
      const lim = lumbarLimit(this.limits);
      if (lim) {
        hooks.draw.push(limitLineHook(lim));
        yRange = (u, min, max) => [Math.min(min, -1.1 * lim.value), Math.max(max, 0)];
      }
    }
    const width = Math.max(300, holder.clientWidth || 560);
    const opts = {
      width,
      height: 240,
      cursor: { sync: { key: this.sync.key }, drag: { x: true, y: false } },
      scales: { x: { time: false }, y: yRange ? { range: yRange } : {} },
      axes: [
        { label: 'time (s)', size: 40 },
        { label: unit, size: 64, values: (u, ticks) => ticks.map(formatNumber) },
      ],
      series: [
        { label: 't (s)', value: (u, v) => formatNumber(v) },
        ...series.map((s, i) => ({
          label: `${s.label} (${unit})`, stroke: kPalette[i % kPalette.length], width: 1.5,
          value: (u, v) => formatNumber(v),
        })),
      ],
      hooks,
    };
    const u = new uPlot(opts, [this.time, ...series.map((s) => s.values)], holder);
    const marker = el('div', { class: 'time-marker' });
    u.over.appendChild(marker);
    u.over.addEventListener('click', () => {
      if (u.cursor.idx !== null && u.cursor.idx !== undefined) this.onPickTime(u.cursor.idx);
    });
    const entry = { id, title, unit, names: series.map((s) => s.name), u, marker, box };
    this.plots.push(entry);
    return entry;
  }

  // Every channel that no plot above shows, one at a time, chosen from a list.
  addExplorer(container, used) {
    const rest = this.ch.names.filter((n) => !used.has(n));
    if (!rest.length) return;
    const select = el('select', { id: 'explorer-select' }, rest.map((n) => el('option', { value: n, text: n })));
    const box = el('div', { class: 'plot card', 'data-plot-id': 'explorer' }, [
      el('h3', {}, [`Other channels (${rest.length}): `, select]),
    ]);
    container.appendChild(box);
    const holder = el('div', { class: 'plot-holder' });
    box.appendChild(holder);
    let entry = null;
    const show = (name) => {
      if (entry) { entry.u.destroy(); this.plots = this.plots.filter((p) => p !== entry); holder.textContent = ''; }
      entry = this.makePlot(holder, box, {
        id: 'explorer', title: `Other channels: ${name}`, unit: unitOf(name).unit,
        series: [{ name, label: baseName(name), values: this.ch.col.get(name) }],
      });
      this.setTimeIndex(this.lastIndex ?? 0);
    };
    select.addEventListener('change', () => show(select.value));
    show(rest[0]);
  }

  // The axis ranges of a plot and the range of its data (for the browser test).
  scale(id) {
    const p = this.plots.find((x) => x.id === id);
    if (!p) return null;
    let lo = Infinity; let hi = -Infinity;
    for (const s of p.u.data.slice(1)) for (const v of s) if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    const { x, y } = p.u.scales;
    const { left, top, width, height } = p.u.bbox; // canvas pixels
    return { xmin: x.min, xmax: x.max, ymin: y.min, ymax: y.max, dataMin: lo, dataMax: hi, bbox: { left, top, width, height } };
  }

  setTimeIndex(i) {
    this.lastIndex = i;
    const t = this.time[i];
    for (const p of this.plots) {
      const x = p.u.valToPos(t, 'x');
      const inside = x >= 0 && x <= p.u.over.clientWidth;
      p.marker.style.display = inside ? 'block' : 'none';
      p.marker.style.left = `${x}px`;
    }
  }

  resize() {
    for (const p of this.plots) {
      const w = Math.max(300, p.box.clientWidth - 24);
      p.u.setSize({ width: w, height: 240 });
    }
    this.setTimeIndex(this.lastIndex ?? 0);
  }
}
