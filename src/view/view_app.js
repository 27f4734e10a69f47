// geoskel's viewer (src/view/view_app.js), inlined into every page. The state of the page
// (loading, ready, or error: and the message) is the data-geoskel attribute of the html
// element, which the browser test reads.
// Options in the address's #fragment: view=iso|x|y|z, colour=distance|level|height|plain,
// style=tubes|lines, size=PX, tube=SCALE, panel=0, front=0.
const root = document.documentElement;
root.dataset.geoskel = 'loading';

function fail(message) {
  root.dataset.geoskel = 'error: ' + message;
  document.getElementById('message').textContent = 'The page could not be shown: ' + message;
  console.error('geoskel view: ' + message);
}
window.addEventListener('error', (event) => fail(String(event.message)));
window.addEventListener('unhandledrejection', (event) => fail(String(event.reason)));

const meta = JSON.parse(document.getElementById('geoskel-meta').textContent);
const hash = new URLSearchParams(location.hash.slice(1));

// One payload: base64 text of a zlib stream of little-endian values.
async function inflate(name) {
  const text = document.getElementById('d-' + name).textContent.trim();
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return await new Response(stream).arrayBuffer();
}

// three.js as ES modules from blob: URLs, so that nothing is fetched; each module's imports
// are pointed at the blob of the module it needs.
async function loadThree() {
  const decoder = new TextDecoder();
  const url = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  const core = url(decoder.decode(await inflate('three-core')));
  const moduleText = decoder.decode(await inflate('three-module'));
  if (!moduleText.includes("'./three.core.js'")) throw new Error('unexpected three.js layout');
  const module = url(moduleText.replaceAll("'./three.core.js'", JSON.stringify(core)));
  const controlsText = decoder.decode(await inflate('orbit-controls'));
  const controls = url(controlsText.replace(/from\s*'three'/g, 'from ' + JSON.stringify(module)));
  const THREE = await import(module);
  const { OrbitControls } = await import(controls);
  return { THREE, OrbitControls };
}

// Viridis, 9 stops: dark blue to yellow, no red, so the skeleton's red stands out.
const kViridis = [[68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37]];
// Levels: alternating cool colours, so that neighbouring level sets differ (the paper's Fig. 4).
const kLevelColours = [[31, 119, 180], [140, 200, 230], [44, 160, 120], [150, 110, 190],
  [70, 90, 160], [120, 190, 150], [90, 160, 210], [190, 170, 220]];
const kUnknown = [176, 176, 176];
const kPlain = [120, 150, 190];

function viridis(t) {
  const x = Math.min(1, Math.max(0, t)) * (kViridis.length - 1);
  const i = Math.min(kViridis.length - 2, Math.floor(x));
  const f = x - i;
  return kViridis[i].map((c, k) => Math.round(c + f * (kViridis[i + 1][k] - c)));
}

function range(values, valid) {
  let low = Infinity;
  let high = -Infinity;
  for (let i = 0; i < values.length; ++i) {
    if (!valid(values[i])) continue;
    if (values[i] < low) low = values[i];
    if (values[i] > high) high = values[i];
  }
  return low <= high ? [low, high] : [0, 0];
}

function formatCount(n) { return Number(n).toLocaleString('en-US'); }
function count(n, noun) { return formatCount(n) + ' ' + noun + (n === 1 ? '' : 's'); }

function fillPanel() {
  const table = document.getElementById('info');
  const rows = [...meta.info,
    ['points', formatCount(meta.pointCount) + (meta.shownCount < meta.pointCount
      ? ' (' + formatCount(meta.shownCount) + ' shown, evenly subsampled)' : '')],
    ['skeleton', count(meta.nodeCount, 'node') + ', ' + count(meta.branchCount, 'branch node') +
      ', ' + count(meta.tipCount, 'tip')],
    ['three.js', meta.three]];
  for (const [key, value] of rows) {
    const tr = table.insertRow();
    tr.insertCell().textContent = key;
    tr.insertCell().textContent = value;
  }
}

async function main() {
  fillPanel();
  if (hash.get('panel') === '0') document.body.classList.add('no-panel');
  const { THREE, OrbitControls } = await loadThree();
  THREE.ColorManagement.enabled = false;  // colours are drawn as given

  const positions = new Float32Array(await inflate('positions'));
  const distance = new Float32Array(await inflate('distance'));
  const level = new Int32Array(await inflate('level'));
  const nodes = new Float32Array(await inflate('nodes'));  // x, y, z, radius
  const parents = new Int32Array(await inflate('parents'));
  const shown = positions.length / 3;
  const nodeCount = parents.length;

  const canvas = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f4, 1);
  renderer.autoClear = false;
  const pointScene = new THREE.Scene();
  const skeletonScene = new THREE.Scene();

  // Bounds of everything shown, for the camera and for sizes that must stay visible.
  const box = new THREE.Box3();
  for (let i = 0; i < shown; ++i) box.expandByPoint(new THREE.Vector3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]));
  for (let i = 0; i < nodeCount; ++i) box.expandByPoint(new THREE.Vector3(nodes[4 * i], nodes[4 * i + 1], nodes[4 * i + 2]));
  if (box.isEmpty()) box.expandByPoint(new THREE.Vector3());
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const extent = Math.max(sphere.radius, 1e-9);

  // Points.
  const pointGeometry = new THREE.BufferGeometry();
  pointGeometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  const colours = new Uint8Array(3 * shown);
  pointGeometry.setAttribute('color', new THREE.BufferAttribute(colours, 3, true));
  const pointMaterial = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
  const points = new THREE.Points(pointGeometry, pointMaterial);
  pointScene.add(points);

  const distanceRange = range(distance, (d) => d >= 0);
  const levelRange = range(level, (l) => l >= 0);
  const heights = new Float32Array(shown);
  for (let i = 0; i < shown; ++i) heights[i] = positions[3 * i + 2] + meta.centre[2];
  const heightRange = range(heights, () => true);
  const modes = {
    distance: { name: meta.distanceName, range: distanceRange, colour: (i) => distance[i] < 0 ? kUnknown
      : viridis((distance[i] - distanceRange[0]) / (distanceRange[1] - distanceRange[0] || 1)) },
    level: { name: meta.levelName, range: levelRange, cyclic: true,
      colour: (i) => level[i] < 0 ? kUnknown : kLevelColours[level[i] % kLevelColours.length] },
    height: { name: 'height (z)', range: heightRange,
      colour: (i) => viridis((heights[i] - heightRange[0]) / (heightRange[1] - heightRange[0] || 1)) },
    plain: { name: 'one colour', colour: () => kPlain },
  };
  const colourSelect = document.getElementById('colour');
  for (const [key, mode] of Object.entries(modes)) colourSelect.add(new Option(mode.name, key));
  colourSelect.value = modes[hash.get('colour')] ? hash.get('colour') : 'distance';

  function colourPoints() {
    const mode = modes[colourSelect.value];
    for (let i = 0; i < shown; ++i) colours.set(mode.colour(i), 3 * i);
    pointGeometry.attributes.color.needsUpdate = true;
    const bar = document.getElementById('legend-bar');
    if (mode.cyclic) {
      bar.style.background = 'linear-gradient(to right,' + kLevelColours.map((c, k) =>
        `rgb(${c}) ${100 * k / kLevelColours.length}% ${100 * (k + 1) / kLevelColours.length}%`).join(',') + ')';
    } else if (mode.range) {
      bar.style.background = 'linear-gradient(to right,' + kViridis.map((c) => `rgb(${c})`).join(',') + ')';
    } else {
      bar.style.background = `rgb(${kPlain})`;
    }
    const digits = (x) => Number.isInteger(x) ? String(x) : x.toPrecision(4);
    document.getElementById('legend-low').textContent = mode.range ? digits(mode.range[0]) : '';
    document.getElementById('legend-high').textContent = mode.range ? digits(mode.range[1]) : '';
  }

  // Skeleton: node degrees as geoskel counts them (skeleton.hpp).
  const children = new Int32Array(nodeCount);
  for (let i = 0; i < nodeCount; ++i) if (parents[i] >= 0) children[parents[i]] += 1;
  const branchNodes = [];
  const tips = [];
  for (let i = 0; i < nodeCount; ++i) {
    const degree = children[i] + (parents[i] >= 0 ? 1 : 0);
    if (degree >= 3) branchNodes.push(i);
    else if (degree <= 1) tips.push(i);
  }
  const node = (i) => new THREE.Vector3(nodes[4 * i], nodes[4 * i + 1], nodes[4 * i + 2]);
  const minimumRadius = extent * 0.002;
  const skeletonColour = 0xd01c1c;
  const tubeMaterial = new THREE.MeshLambertMaterial({ color: skeletonColour });
  const lineMaterial = new THREE.LineBasicMaterial({ color: skeletonColour });
  const branchMaterial = new THREE.MeshLambertMaterial({ color: 0x1a1a1a });
  const tipMaterial = new THREE.MeshLambertMaterial({ color: 0xff9900 });
  const sphereGeometry = new THREE.SphereGeometry(1, 16, 10);
  const skeletonGroup = new THREE.Group();
  skeletonScene.add(skeletonGroup);
  // three.js lights are physical (Lambert divides by pi): these give about 0.5 ambient + 0.65 N.L.
  skeletonScene.add(new THREE.AmbientLight(0xffffff, 1.5));
  const light = new THREE.DirectionalLight(0xffffff, 2.0);
  skeletonScene.add(light);

  // Frusta between parent and child with radial normals, one merged geometry.
  function tubeGeometry(scale) {
    const sides = 10;
    const vertices = [];
    const normals = [];
    const indices = [];
    const axis = new THREE.Vector3();
    const u = new THREE.Vector3();
    const v = new THREE.Vector3();
    const normal = new THREE.Vector3();
    for (let i = 0; i < nodeCount; ++i) {
      const p = parents[i];
      if (p < 0) continue;
      const a = node(p);
      const b = node(i);
      axis.subVectors(b, a);
      if (axis.lengthSq() === 0) continue;
      axis.normalize();
      u.set(1, 0, 0);
      if (Math.abs(axis.x) > 0.9) u.set(0, 1, 0);
      u.crossVectors(axis, u).normalize();
      v.crossVectors(axis, u);
      const first = vertices.length / 3;
      for (const [centre, radius] of [[a, nodes[4 * p + 3]], [b, nodes[4 * i + 3]]]) {
        const r = Math.max(scale * radius, minimumRadius);
        for (let s = 0; s < sides; ++s) {
          const angle = 2 * Math.PI * s / sides;
          normal.copy(u).multiplyScalar(Math.cos(angle)).addScaledVector(v, Math.sin(angle));
          vertices.push(centre.x + r * normal.x, centre.y + r * normal.y, centre.z + r * normal.z);
          normals.push(normal.x, normal.y, normal.z);
        }
      }
      for (let s = 0; s < sides; ++s) {
        const t = (s + 1) % sides;
        indices.push(first + s, first + t, first + sides + s, first + t, first + sides + t, first + sides + s);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
    geometry.setAttribute('normal', new THREE.Float32BufferAttribute(normals, 3));
    geometry.setIndex(indices);
    return geometry;
  }

  function spheres(list, material, radius) {
    const mesh = new THREE.InstancedMesh(sphereGeometry, material, Math.max(1, list.length));
    mesh.count = list.length;
    const matrix = new THREE.Matrix4();
    list.forEach((i, k) => {
      const r = radius(i);
      matrix.makeScale(r, r, r).setPosition(node(i));
      mesh.setMatrixAt(k, matrix);
    });
    return mesh;
  }

  const styleSelect = document.getElementById('style');
  const tubeSlider = document.getElementById('tube');
  styleSelect.value = hash.get('style') === 'lines' ? 'lines' : 'tubes';
  tubeSlider.value = hash.get('tube') || '0.25';

  function buildSkeleton() {
    for (const child of [...skeletonGroup.children]) {
      skeletonGroup.remove(child);
      if (child.geometry !== sphereGeometry) child.geometry.dispose();
    }
    const scale = Number(tubeSlider.value);
    document.getElementById('tube-value').textContent = scale.toFixed(2);
    const tubes = styleSelect.value === 'tubes';
    const tubeRadius = (i) => tubes ? Math.max(scale * nodes[4 * i + 3], minimumRadius) : 0;
    if (tubes) {
      skeletonGroup.add(new THREE.Mesh(tubeGeometry(scale), tubeMaterial));
      skeletonGroup.add(spheres([...Array(nodeCount).keys()], tubeMaterial, tubeRadius));
    } else {
      const vertices = [];
      for (let i = 0; i < nodeCount; ++i) {
        if (parents[i] < 0) continue;
        vertices.push(...node(parents[i]).toArray(), ...node(i).toArray());
      }
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
      skeletonGroup.add(new THREE.LineSegments(geometry, lineMaterial));
    }
    const marker = (i) => Math.max(1.6 * tubeRadius(i), extent * 0.012);
    skeletonGroup.add(spheres(branchNodes, branchMaterial, marker));
    skeletonGroup.add(spheres(tips, tipMaterial, (i) => 0.8 * marker(i)));
  }

  // Camera: the whole scene in view, from an axis or from a three-quarter view, z up.
  const camera = new THREE.PerspectiveCamera(40, 1, extent / 1000, extent * 100);
  const view = hash.get('view') || 'iso';
  const directions = { x: [1, 0, 0], y: [0, -1, 0], z: [0, 0, 1], iso: [1, -1.4, 0.9] };
  const direction = new THREE.Vector3(...(directions[view] || directions.iso)).normalize();
  if (view === 'z') camera.up.set(0, 1, 0); else camera.up.set(0, 0, 1);
  const fit = 1.1 * extent / Math.sin(THREE.MathUtils.degToRad(20));
  camera.position.copy(sphere.center).addScaledVector(direction, fit);
  camera.lookAt(sphere.center);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(sphere.center);
  controls.update();
  controls.saveState();

  const frontBox = document.getElementById('front');
  const showPoints = document.getElementById('show-points');
  const showSkeleton = document.getElementById('show-skeleton');
  if (hash.get('front') === '0') frontBox.checked = false;

  function render() {
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    if (canvas.width !== Math.floor(width * renderer.getPixelRatio()) ||
        canvas.height !== Math.floor(height * renderer.getPixelRatio())) {
      renderer.setSize(width, height, false);
      camera.aspect = width / Math.max(1, height);
      camera.updateProjectionMatrix();
    }
    light.position.copy(camera.position);
    points.visible = showPoints.checked;
    skeletonGroup.visible = showSkeleton.checked;
    renderer.clear();
    renderer.render(pointScene, camera);
    if (frontBox.checked) renderer.clearDepth();  // the skeleton shows through the surface
    renderer.render(skeletonScene, camera);
  }

  const sizeSlider = document.getElementById('size');
  sizeSlider.value = hash.get('size') || (shown < 50000 ? '3' : '2');
  function resizePoints() {
    pointMaterial.size = Number(sizeSlider.value) * (window.devicePixelRatio || 1);
    document.getElementById('size-value').textContent = sizeSlider.value;
  }
  sizeSlider.addEventListener('input', () => { resizePoints(); render(); });
  colourSelect.addEventListener('change', () => { colourPoints(); render(); });
  styleSelect.addEventListener('change', () => { buildSkeleton(); render(); });
  tubeSlider.addEventListener('input', () => { buildSkeleton(); render(); });
  for (const checkbox of [frontBox, showPoints, showSkeleton]) checkbox.addEventListener('change', render);
  document.getElementById('reset').addEventListener('click', () => { controls.reset(); render(); });
  controls.addEventListener('change', render);
  window.addEventListener('resize', render);

  resizePoints();
  colourPoints();
  buildSkeleton();
  render();
  if (!renderer.getContext()) throw new Error('no WebGL context');
  root.dataset.geoskel = 'ready';
}

main().catch((error) => fail(error && error.message ? error.message : String(error)));
