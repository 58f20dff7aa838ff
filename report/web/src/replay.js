// The 3D replay: the robot's collision shapes (boxes, spheres) placed per frame from the placements
// computed in C++, the ground and platforms, the target pose, and ground-reaction-force arrows.
// World z is up. Play, pause, scrub and speed controls; the time is interpolated between frames
// (positions linearly, orientations by slerp).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const kRoleColor = {
  trunk: 0x3b6ea8, thigh: 0x4f8fd1, calf: 0x7fb3e6, knee: 0x2b4f7a, foot: 0x222222, other: 0x888888,
};
const kForceScale = 0.0025;  // m of arrow per N: 200 N (about 1.6 body weights) is 0.5 m
const kFootNames = ['FR', 'FL', 'RR', 'RL'];

function webglAvailable() {
  try {
    const canvas = document.createElement('canvas');
    return !!(canvas.getContext('webgl2') || canvas.getContext('webgl'));
  } catch (e) {
    return false;
  }
}

function rotationVectorToQuaternion(rv) {
  const angle = Math.hypot(rv[0], rv[1], rv[2]);
  const q = new THREE.Quaternion();
  if (angle > 1e-12) {
    q.setFromAxisAngle(new THREE.Vector3(rv[0] / angle, rv[1] / angle, rv[2] / angle), angle);
  }
  return q;
}

function shapeGeometry(shape) {
  if (shape.type === 'box') return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
  return new THREE.SphereGeometry(shape.radius, 20, 14);
}

// The controls' DOM: play/pause, a scrub slider, a speed selector and the time readout.
function buildControls(container, duration) {
  const bar = document.createElement('div');
  bar.className = 'replay-controls';
  bar.innerHTML =
    '<button id="replay-play" type="button">Play</button>' +
    `<input id="replay-scrub" type="range" min="0" max="${duration}" step="0.001" value="0">` +
    '<label>speed <select id="replay-speed">' +
    '<option value="0.05">0.05x</option><option value="0.1">0.1x</option>' +
    '<option value="0.25" selected>0.25x</option><option value="0.5">0.5x</option>' +
    '<option value="1">1x</option></select></label>' +
    '<label><input id="replay-follow" type="checkbox" checked> follow</label>' +
    '<label><input id="replay-forces" type="checkbox" checked> forces</label>' +
    '<span id="replay-time" data-time="0">t = 0.000 s</span>' +
    '<span id="replay-mode"></span>';
  container.appendChild(bar);
  return {
    play: bar.querySelector('#replay-play'),
    scrub: bar.querySelector('#replay-scrub'),
    speed: bar.querySelector('#replay-speed'),
    follow: bar.querySelector('#replay-follow'),
    forces: bar.querySelector('#replay-forces'),
    time: bar.querySelector('#replay-time'),
    mode: bar.querySelector('#replay-mode'),
  };
}

export function initReplay(container, data, state, onTime) {
  const replay = data.replay;
  if (!replay || !replay.t || replay.t.length === 0) {
    container.insertAdjacentHTML('beforeend',
      '<p class="missing">No replay: this run has no simulation log (state.csv).</p>');
    return { seek() {} };
  }
  const times = replay.t;
  const nframes = times.length;
  const nshapes = replay.shapes.length;
  const t0 = times[0];
  const duration = times[nframes - 1] - t0;
  state.duration = duration;
  state.frames = nframes;
  state.time = t0;

  const view = document.createElement('div');
  view.className = 'replay-view';
  container.appendChild(view);
  const ui = buildControls(container, duration);
  if (replay.source === 'plan') {
    container.insertAdjacentHTML('afterbegin',
      '<p class="missing" id="replay-source">No simulation log: this replays the plan ' +
      '(joint_plan.csv), not a simulation.</p>');
  }

  let renderer = null;
  if (webglAvailable()) {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    state.webgl = true;
  } else {
    view.insertAdjacentHTML('beforeend',
      '<p class="missing">This browser has no WebGL: the 3D view is off (plots below still work).</p>');
  }

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f6f8);
  const camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.01, 100);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  // Ground (z = 0) with a 0.1 m grid, and the platforms.
  const grid = new THREE.GridHelper(10, 100, 0x99a3ad, 0xd0d6dc);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(10, 10),
    new THREE.MeshLambertMaterial({ color: 0xe3e7ea }));
  ground.position.z = -0.001;
  scene.add(ground);
  for (const p of (data.terrain && data.terrain.platforms) || []) {
    const box = new THREE.Mesh(new THREE.BoxGeometry(p.size[0], p.size[1], p.size[2]),
      new THREE.MeshLambertMaterial({ color: 0xb08d57 }));
    box.position.set(p.center[0], p.center[1], p.center[2]);
    scene.add(box);
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry),
      new THREE.LineBasicMaterial({ color: 0x6b5230 }));
    edges.position.copy(box.position);
    scene.add(edges);
  }

  // The target pose: the trunk's outline where the jump should end.
  const trunkShape = replay.shapes.find((s) => s.role === 'trunk');
  if (data.target && data.target.position && trunkShape) {
    const outline = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(...trunkShape.size)),
      new THREE.LineBasicMaterial({ color: 0x2e9e44 }));
    outline.position.set(...data.target.position);
    outline.quaternion.copy(rotationVectorToQuaternion(data.target.rotation_vector || [0, 0, 0]));
    scene.add(outline);
    outline.add(new THREE.AxesHelper(0.15));
  }

  // Paths: the SRB reference (dashed green) and the base as simulated (grey).
  function addPath(points, material) {
    if (!points || points.length < 2) return;
    const geometry = new THREE.BufferGeometry().setFromPoints(
      points.filter((p) => p && p.every(Number.isFinite)).map((p) => new THREE.Vector3(...p)));
    const line = new THREE.Line(geometry, material);
    line.computeLineDistances();
    scene.add(line);
  }
  addPath(replay.ref_path, new THREE.LineDashedMaterial({ color: 0x2e9e44, dashSize: 0.02, gapSize: 0.015 }));
  addPath(replay.base_path, new THREE.LineBasicMaterial({ color: 0x777777 }));

  const meshes = replay.shapes.map((shape) => {
    const mesh = new THREE.Mesh(shapeGeometry(shape),
      new THREE.MeshStandardMaterial({ color: kRoleColor[shape.role] || kRoleColor.other,
        roughness: 0.6, metalness: 0.1 }));
    scene.add(mesh);
    return mesh;
  });
  const arrows = kFootNames.map(() => {
    const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1,
      0xd9480f, 0.04, 0.025);
    arrow.visible = false;
    scene.add(arrow);
    return arrow;
  });

  let controls = null;
  if (renderer) {
    view.appendChild(renderer.domElement);
    controls = new OrbitControls(camera, renderer.domElement);
  }
  const base0 = new THREE.Vector3(replay.poses[0], replay.poses[1], replay.poses[2]);
  // Side-on to the jump's travel (computed with the frames in C++), a little from above.
  const azimuth = ((replay.camera_azimuth_deg ?? -70) * Math.PI) / 180;
  camera.position.set(base0.x + 1.7 * Math.cos(azimuth), base0.y + 1.7 * Math.sin(azimuth),
    base0.z + 0.6);
  if (controls) {
    controls.target.copy(base0);
    controls.update();
  }

  function resize() {
    if (!renderer) return;
    const width = Math.max(320, view.clientWidth);
    const height = Math.round(width * 9 / 16);
    renderer.setSize(width, height, true);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  const qa = new THREE.Quaternion();
  const qb = new THREE.Quaternion();
  const lastFollow = base0.clone();
  function pose(t) {
    // Frames are uniform in time: index by arithmetic, blend the two neighbours.
    const u = nframes > 1 ? ((t - t0) / duration) * (nframes - 1) : 0;
    const k = Math.min(Math.max(Math.floor(u), 0), Math.max(nframes - 2, 0));
    const k1 = Math.min(k + 1, nframes - 1);
    const s = Math.min(Math.max(u - k, 0), 1);
    for (let i = 0; i < nshapes; ++i) {
      const a = (k * nshapes + i) * 7;
      const b = (k1 * nshapes + i) * 7;
      const P = replay.poses;
      meshes[i].position.set(P[a] + s * (P[b] - P[a]), P[a + 1] + s * (P[b + 1] - P[a + 1]),
        P[a + 2] + s * (P[b + 2] - P[a + 2]));
      qa.set(P[a + 3], P[a + 4], P[a + 5], P[a + 6]);
      qb.set(P[b + 3], P[b + 4], P[b + 5], P[b + 6]);
      meshes[i].quaternion.slerpQuaternions(qa, qb, s);
    }
    const nearest = s < 0.5 ? k : k1;
    for (let f = 0; f < 4; ++f) {
      const arrow = arrows[f];
      const shape = replay.feet ? replay.feet[f] : -1;
      if (!replay.forces || shape == null || shape < 0 || !ui.forces.checked) {
        arrow.visible = false;
        continue;
      }
      const F = replay.forces;
      const fx = F[nearest * 12 + 3 * f], fy = F[nearest * 12 + 3 * f + 1];
      const fz = F[nearest * 12 + 3 * f + 2];
      const magnitude = Math.hypot(fx, fy, fz);
      arrow.visible = magnitude > 1;
      if (!arrow.visible) continue;
      arrow.position.copy(meshes[shape].position);
      arrow.setDirection(new THREE.Vector3(fx / magnitude, fy / magnitude, fz / magnitude));
      arrow.setLength(Math.max(magnitude * kForceScale, 0.05), 0.04, 0.025);
    }
    if (replay.mode) {
      const mode = replay.mode[nearest];
      ui.mode.textContent = mode >= 1 ? 'mode: landing controller' : 'mode: jumping (tracking)';
      ui.mode.className = mode >= 1 ? 'mode-landing' : 'mode-jumping';
    }
    if (controls && ui.follow.checked && trunkShape) {
      const trunk = meshes[replay.shapes.indexOf(trunkShape)].position;
      const delta = trunk.clone().sub(lastFollow);
      camera.position.add(delta);
      controls.target.add(delta);
      lastFollow.copy(trunk);
    }
  }

  function render() {
    if (controls) controls.update();
    if (renderer) renderer.render(scene, camera);
  }

  function setTime(t) {
    const clamped = Math.min(Math.max(t, t0), t0 + duration);
    state.time = clamped;
    ui.time.dataset.time = clamped.toFixed(4);
    ui.time.textContent = `t = ${clamped.toFixed(3)} s`;
    ui.scrub.value = String(clamped - t0);
    pose(clamped);
    onTime(clamped);
  }

  let lastWall = null;
  function frame(now) {
    if (state.playing) {
      if (lastWall != null) {
        const next = state.time + ((now - lastWall) / 1000) * Number(ui.speed.value);
        if (next >= t0 + duration) {
          setTime(t0 + duration);
          setPlaying(false);
        } else {
          setTime(next);
        }
      }
      lastWall = now;
    }
    render();
    requestAnimationFrame(frame);
  }
  function setPlaying(playing) {
    if (playing && state.time >= t0 + duration) setTime(t0);
    state.playing = playing;
    lastWall = null;
    ui.play.textContent = playing ? 'Pause' : 'Play';
  }
  ui.play.addEventListener('click', () => setPlaying(!state.playing));
  ui.scrub.addEventListener('input', () => setTime(t0 + Number(ui.scrub.value)));
  document.addEventListener('keydown', (e) => {
    if (e.key === ' ' && e.target === document.body) {
      e.preventDefault();
      setPlaying(!state.playing);
    }
  });
  ui.forces.addEventListener('change', () => pose(state.time));

  setTime(t0);
  requestAnimationFrame(frame);
  return { seek: (t) => setTime(t) };
}
