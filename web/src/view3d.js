// The 3D view (three.js), in aircraft axes (x forward, y left, z up, m), so the seat, floor,
// cabin planes and belt anchors stay still and the occupant moves. Each model.json surface is
// a unit sphere or cylinder scaled by its semi-axes, placed by its offset and rotation in segment
// axes, and carried by its segment, whose pose per output row comes from the channels
// <seg>_x_m/_y_m/_z_m and the quaternion <seg>_qw_1.. (else the Euler angles <seg>_yaw_deg..,
// Z-y'-x'' sequence of the paper's Fig. 2).
import {
  WebGLRenderer, Scene, OrthographicCamera, Group, Mesh, SphereGeometry, CylinderGeometry, PlaneGeometry,
  MeshLambertMaterial, MeshBasicMaterial, LineBasicMaterial, Line, LineSegments, EdgesGeometry, BufferGeometry,
  Float32BufferAttribute, Vector3, Quaternion, Euler, Matrix4, Box3, AmbientLight, DirectionalLight, Color, DoubleSide,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const kSegmentColours = {
  head: 0xe8b89a, neck: 0xd9a585, chest: 0x5b8bd9, pelvis: 0x3d6bb3,
  upper_arm_l: 0x7ea6e0, upper_arm_r: 0x7ea6e0, forearm_l: 0xe8b89a, forearm_r: 0xe8b89a,
  thigh_l: 0x4c7cc4, thigh_r: 0x4c7cc4, leg_l: 0x6d95d6, leg_r: 0x6d95d6,
};
const kBeltRadius = 0.008; // m, drawn half-width of 50 mm webbing seen edge-on; display only
const kUnitY = new Vector3(0, 1, 0);

function basisMatrix(p) {
  // Plane rectangle: u axis, v = n x u, normal n; centred at point_m.
  const n = new Vector3(...p.normal).normalize();
  const u = new Vector3(...(p.u_axis ?? [1, 0, 0]));
  u.addScaledVector(n, -u.dot(n)).normalize();
  const v = new Vector3().crossVectors(n, u);
  const m = new Matrix4().makeBasis(u, v, n);
  m.setPosition(new Vector3(...p.point_m));
  return m;
}

function planeMesh(p, colour, opacity, fallbackHalf = [0.75, 0.75]) {
  const half = p.half_extent_m ?? fallbackHalf;
  const geo = new PlaneGeometry(2 * half[0], 2 * half[1]);
  const g = new Group();
  const mesh = new Mesh(geo, new MeshLambertMaterial({ color: colour, transparent: true, opacity, side: DoubleSide, depthWrite: false }));
  const edges = new LineSegments(new EdgesGeometry(geo), new LineBasicMaterial({ color: new Color(colour).multiplyScalar(0.6) }));
  g.add(mesh, edges);
  g.matrixAutoUpdate = false;
  g.matrix.copy(basisMatrix(p));
  return g;
}

function tensionColour(f) {
  // 0 -> blue, 1 -> red (hue 240° to 0°).
  const c = new Color();
  c.setHSL((2 / 3) * (1 - Math.max(0, Math.min(1, f))), 0.9, 0.45);
  return c;
}

export class View3D {
  constructor(ch, summary, model) {
    this.ch = ch;
    this.summary = summary;
    this.model = model;
    this.time = ch.col.get('time_s');
    this.missing = [];
  }

  // Builds the scene into `container`; throws when WebGL is not available.
  build(container) {
    this.container = container;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0xf4f6fa);
    container.appendChild(this.renderer.domElement);
    this.scene = new Scene();
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
    this.buildOccupant();
    this.buildSeatAndCabin();
    this.buildBelts();
    this.buildHeadPath();
    this.buildContacts();
    this.camera = new OrthographicCamera(-1, 1, 1, -1, -50, 50);
    // The views frame the seat and the occupant over the whole run (about 40 poses sampled).
    // (Box3 reads matrixWorld, which only render() or updateMatrixWorld() computes.)
    this.fitBox = new Box3();
    this.scene.updateMatrixWorld(true);
    for (const o of this.fitObjects) this.fitBox.expandByObject(o);
    const stride = Math.max(1, Math.floor(this.ch.rows / 40));
    for (let i = 0; i < this.ch.rows; i += stride) {
      this.pose(i);
      this.occupant.updateMatrixWorld(true);
      this.fitBox.expandByObject(this.occupant);
    }
    if (this.fitBox.isEmpty()) this.fitBox.setFromCenterAndSize(new Vector3(0, 0, 0.3), new Vector3(1.5, 1, 1.5));
    this.setFrame(0);
    this.resize();
    this.setView('side');
  }

  col(name) { return this.ch.col.get(name); }

  buildOccupant() {
    this.occupant = new Group();
    this.segments = [];
    for (const seg of this.model.segments ?? []) {
      const n = seg.name;
      const pos = [this.col(`${n}_x_m`), this.col(`${n}_y_m`), this.col(`${n}_z_m`)];
      const quat = [this.col(`${n}_qw_1`), this.col(`${n}_qx_1`), this.col(`${n}_qy_1`), this.col(`${n}_qz_1`)];
      const euler = [this.col(`${n}_yaw_deg`), this.col(`${n}_pitch_deg`), this.col(`${n}_roll_deg`)];
      const hasQuat = quat.every(Boolean);
      const hasEuler = euler.every(Boolean);
      if (!pos.every(Boolean) || (!hasQuat && !hasEuler)) { this.missing.push(`pose of ${n}`); continue; }
      const group = new Group();
      const colour = kSegmentColours[n] ?? 0x8899aa;
      const mat = new MeshLambertMaterial({ color: colour });
      for (const s of seg.surfaces ?? []) {
        const [a, b, c] = s.semi_axes_m;
        let geo;
        if (s.shape === 'cylinder') {
          geo = new CylinderGeometry(1, 1, 2, 24);
          geo.rotateX(Math.PI / 2); // three's cylinder runs along y; the model's along local z
        } else {
          geo = new SphereGeometry(1, 24, 16);
        }
        const mesh = new Mesh(geo, mat);
        const r = s.rotation ?? [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
        const o = s.offset_m ?? [0, 0, 0];
        // p_segment = R * diag(a, b, c) * p_unit + offset (R: surface axes in segment axes).
        mesh.matrixAutoUpdate = false;
        mesh.matrix.set(
          r[0][0] * a, r[0][1] * b, r[0][2] * c, o[0],
          r[1][0] * a, r[1][1] * b, r[1][2] * c, o[1],
          r[2][0] * a, r[2][1] * b, r[2][2] * c, o[2],
          0, 0, 0, 1);
        mesh.userData.surface = `${n}/${s.name}`;
        group.add(mesh);
      }
      this.occupant.add(group);
      this.segments.push({ name: n, group, pos, quat: hasQuat ? quat : null, euler });
    }
    this.scene.add(this.occupant);
  }

  buildSeatAndCabin() {
    this.fitObjects = [];
    for (const p of this.model.seat?.planes ?? []) {
      const m = planeMesh(p, 0xb08850, 0.55);
      this.scene.add(m);
      this.fitObjects.push(m);
    }
    if (this.model.floor) {
      const f = this.model.floor;
      const m = planeMesh({ point_m: f.point_m, normal: f.normal, u_axis: [1, 0, 0], half_extent_m: [0.8, 0.6] }, 0x999999, 0.35);
      this.scene.add(m);
    }
    for (const p of this.model.cabin_planes ?? []) {
      this.scene.add(planeMesh(p, 0x66aadd, 0.2));
    }
  }

  // Each belt section is drawn as a path: its `from` end, the point where its belt leaves the
  // torso (channels <section>_contact_x_m.. or, for lap_left/lap_right, lap_contact_x_m..), and
  // its `to` end. An end is an anchor of model.json (fixed) or a point the channels give
  // (<name>_x_m.. or <name>_contact_x_m..); ends without a position (a buckle the run does not
  // place) are left out, and a section with fewer than two points is listed as not shown.
  buildBelts() {
    this.belts = [];
    const belts = this.model.belts;
    if (!belts) return;
    const anchors = belts.anchors ?? {};
    const moving = (stem) => {
      const c = [this.col(`${stem}_x_m`), this.col(`${stem}_y_m`), this.col(`${stem}_z_m`)];
      return c.every(Boolean) ? { cols: c } : null;
    };
    const end = (name) => (anchors[name] ? { fixed: new Vector3(...anchors[name]) } : moving(name) ?? moving(`${name}_contact`));
    let maxT = 0;
    for (const n of this.ch.names) {
      if (!n.endsWith('_tension_N')) continue;
      for (const v of this.col(n)) if (v !== null && v > maxT) maxT = v;
    }
    this.maxTension = maxT;
    const geo = new CylinderGeometry(1, 1, 1, 8);
    for (const s of belts.sections ?? []) {
      const contact = moving(`${s.name}_contact`) ?? moving(`${s.name.split('_')[0]}_contact`);
      const points = [end(s.from), contact, end(s.to)].filter(Boolean);
      if (points.length < 2) { this.missing.push(`belt section ${s.name} (no position for ${s.from}, ${s.to} or its contact point)`); continue; }
      const material = new MeshBasicMaterial({ color: 0x888888 });
      const pieces = [];
      for (let k = 0; k + 1 < points.length; ++k) {
        const mesh = new Mesh(geo, material);
        this.scene.add(mesh);
        pieces.push({ a: points[k], b: points[k + 1], mesh });
      }
      this.belts.push({ name: s.name, pieces, material, tension: this.col(`${s.name}_tension_N`) ?? null });
    }
    for (const p of Object.values(anchors)) {
      const m = new Mesh(new SphereGeometry(0.012, 12, 8), new MeshBasicMaterial({ color: 0x333333 }));
      m.position.set(...p);
      this.scene.add(m);
    }
  }

  buildHeadPath() {
    const c = [this.col('head_x_m'), this.col('head_y_m'), this.col('head_z_m')];
    if (!c.every(Boolean)) { this.missing.push('head path (head_x_m, head_y_m, head_z_m)'); return; }
    const pts = [];
    for (let i = 0; i < this.ch.rows; ++i) pts.push(c[0][i] ?? 0, c[1][i] ?? 0, c[2][i] ?? 0);
    const full = new BufferGeometry();
    full.setAttribute('position', new Float32BufferAttribute(pts, 3));
    this.scene.add(new Line(full, new LineBasicMaterial({ color: 0xbbbbbb })));
    const traced = new BufferGeometry();
    traced.setAttribute('position', new Float32BufferAttribute(pts, 3));
    this.headTrace = new Line(traced, new LineBasicMaterial({ color: 0xd0208a }));
    this.scene.add(this.headTrace);
  }

  buildContacts() {
    this.contacts = [];
    for (const c of this.summary.contacts ?? []) {
      if (!Array.isArray(c.point_m) || c.point_m.length !== 3) continue;
      const m = new Mesh(new SphereGeometry(0.02, 16, 12), new MeshBasicMaterial({ color: 0xff2020 }));
      m.position.set(...c.point_m);
      this.scene.add(m);
      this.contacts.push({ t: c.t_first_s ?? 0, mesh: m });
    }
  }

  setFrame(i) {
    this.pose(i);
    this.render();
  }

  // Places segments, belts, head trace and contact markers for output row i.
  pose(i) {
    this.frame = i;
    const t = this.time[i];
    const q = new Quaternion();
    const e = new Euler();
    const d2r = Math.PI / 180;
    for (const s of this.segments) {
      s.group.position.set(s.pos[0][i] ?? 0, s.pos[1][i] ?? 0, s.pos[2][i] ?? 0);
      if (s.quat) q.set(s.quat[1][i] ?? 0, s.quat[2][i] ?? 0, s.quat[3][i] ?? 0, s.quat[0][i] ?? 1).normalize();
      else q.setFromEuler(e.set((s.euler[2][i] ?? 0) * d2r, (s.euler[1][i] ?? 0) * d2r, (s.euler[0][i] ?? 0) * d2r, 'ZYX'));
      s.group.quaternion.copy(q);
    }
    const pa = new Vector3(); const pb = new Vector3(); const dir = new Vector3();
    const at = (end, out) => (end.fixed ? out.copy(end.fixed) : out.set(end.cols[0][i] ?? 0, end.cols[1][i] ?? 0, end.cols[2][i] ?? 0));
    for (const b of this.belts) {
      for (const piece of b.pieces) {
        at(piece.a, pa); at(piece.b, pb);
        dir.subVectors(pb, pa);
        const len = dir.length();
        piece.mesh.visible = len > 1e-6;
        if (!piece.mesh.visible) continue;
        piece.mesh.position.addVectors(pa, pb).multiplyScalar(0.5);
        piece.mesh.quaternion.setFromUnitVectors(kUnitY, dir.divideScalar(len));
        piece.mesh.scale.set(kBeltRadius, len, kBeltRadius);
      }
      const tension = b.tension ? (b.tension[i] ?? 0) : null;
      b.material.color.copy(tension === null ? new Color(0x888888) : tensionColour(this.maxTension > 0 ? tension / this.maxTension : 0));
    }
    if (this.headTrace) this.headTrace.geometry.setDrawRange(0, i + 1);
    for (const c of this.contacts) c.mesh.visible = t >= c.t;
  }

  setView(name) {
    this.viewName = name;
    const box = this.fitBox;
    const centre = box.getCenter(new Vector3());
    const size = box.getSize(new Vector3());
    const cam = this.camera;
    if (name === 'front') { cam.up.set(0, 0, 1); cam.position.copy(centre).add(new Vector3(10, 0, 0)); this.span = [size.y, size.z]; }
    else if (name === 'top') { cam.up.set(1, 0, 0); cam.position.copy(centre).add(new Vector3(0, 0, 10)); this.span = [size.y, size.x]; }
    else { cam.up.set(0, 0, 1); cam.position.copy(centre).add(new Vector3(0, -10, 0)); this.span = [size.x, size.z]; }
    cam.lookAt(centre);
    cam.zoom = 1;
    if (this.controls) this.controls.dispose();
    this.controls = new OrbitControls(cam, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.updateFrustum();
    this.render();
  }

  updateFrustum() {
    const w = this.width; const h = this.height;
    const [sw, sh] = this.span ?? [1.5, 1.5];
    // Fit the box with a 15 % margin, keeping the canvas aspect.
    const halfH = 0.575 * Math.max(sh, (sw * h) / w, 1.0); // at least ~1.15 m tall: a lone segment is not blown up
    const halfW = (halfH * w) / h;
    Object.assign(this.camera, { left: -halfW, right: halfW, top: halfH, bottom: -halfH });
    this.camera.updateProjectionMatrix();
  }

  resize() {
    this.width = Math.max(320, this.container.clientWidth);
    this.height = Math.round(Math.min(560, Math.max(320, this.width * 0.6)));
    this.renderer.setSize(this.width, this.height);
    if (this.span) this.updateFrustum();
    this.render();
  }

  // What the scene shows at the current frame (for the browser test and a curious user).
  state() {
    return {
      frame: this.frame,
      t: this.time[this.frame],
      view: this.viewName,
      belts: this.belts.map((b) => ({ name: b.name, colour: `#${b.material.color.getHexString()}`, pieces: b.pieces.length })),
      contactsShown: this.contacts.filter((c) => c.mesh.visible).length,
      contacts: this.contacts.length,
      headTraced: this.headTrace ? this.headTrace.geometry.drawRange.count : 0,
      segments: this.segments.length,
    };
  }

  render() {
    if (this.renderer && this.camera) this.renderer.render(this.scene, this.camera);
  }
}
