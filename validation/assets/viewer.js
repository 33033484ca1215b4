// The HTML report's 3D view (validation/interactive.py writes the page around it).
// three.js is inlined as text (script elements of type text/plain): it is turned into
// module URLs here, each module's imports pointed at the ones made before it, because an
// inline module cannot import another script element. Then each .view element of the page
// gets a three.js scene: the surface, one group of highlights per finding code, orbit
// controls; rows of the findings table with a data-code frame that code's elements.
const MODULES = JSON.parse(document.getElementById('meshgen-js-modules').textContent);
const urls = {};
for (const name of MODULES) {
  let source = document.getElementById('meshgen-js-' + name).textContent;
  if (urls['three.module.js']) source = source.replaceAll("from 'three'", `from '${urls['three.module.js']}'`);
  for (const [done, url] of Object.entries(urls)) source = source.replaceAll(`'./${done}'`, `'${url}'`);
  urls[name] = URL.createObjectURL(new Blob([source], {type: 'text/javascript'}));
}
const THREE = await import(urls['three.module.js']);
const {OrbitControls} = await import(urls['OrbitControls.js']);
const {LineMaterial} = await import(urls['LineMaterial.js']);
const {LineSegmentsGeometry} = await import(urls['LineSegmentsGeometry.js']);
const {LineSegments2} = await import(urls['LineSegments2.js']);

function decode(text, Type) {
  const bytes = Uint8Array.from(atob(text), c => c.charCodeAt(0));
  return new Type(bytes.buffer);
}
const vec = a => new THREE.Vector3(a[0], a[1], a[2]);

function overviewCamera(bounds) {
  const low = vec(bounds[0]), high = vec(bounds[1]);
  const centre = low.clone().add(high).multiplyScalar(0.5);
  const radius = Math.max(high.distanceTo(low) / 2, 1e-6);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(40) / 2) * 1.1;
  const towards = new THREE.Vector3(1, 0.8, 1.4).normalize().multiplyScalar(distance);
  return {position: centre.clone().add(towards).toArray(), target: centre.toArray(), up: [0, 1, 0], fov: 40};
}

// One WebGL renderer draws every view and each view copies the picture into a 2D canvas of
// its own: a browser keeps only about 16 WebGL contexts alive, and a report of many files
// has a view for each.
let shared = null;
function sharedRenderer() {
  if (!shared) {
    shared = new THREE.WebGLRenderer({antialias: true});
    shared.setPixelRatio(window.devicePixelRatio);
  }
  return shared;
}

function makeView(element, index) {
  const data = JSON.parse(element.querySelector('script.view-data').textContent);
  const box = element.querySelector('.canvas');
  const renderer = sharedRenderer();
  const canvas = document.createElement('canvas');
  canvas.style.width = '100%';
  canvas.style.height = '100%';
  box.appendChild(canvas);
  const context = canvas.getContext('2d');
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(data.background);
  const positions = decode(data.positions, Float32Array);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(decode(data.triangles, Uint32Array), 1));
  // pushed back a little so that tints and lines on the surface are drawn over it
  const surface = new THREE.MeshPhongMaterial({color: 0x9aa5b1, flatShading: true, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1});
  scene.add(new THREE.Mesh(geometry, surface));
  scene.add(new THREE.LineSegments(new THREE.WireframeGeometry(geometry),
    new THREE.LineBasicMaterial({color: 0x000000, transparent: true, opacity: 0.3})));
  const camera = new THREE.PerspectiveCamera(40, box.clientWidth / box.clientHeight, 0.01, 100);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.2));
  const headlight = new THREE.DirectionalLight(0xffffff, 1.6);
  headlight.position.set(0.3, 0.5, 1);
  camera.add(headlight);

  const groups = {};
  for (const g of data.groups) {
    const group = new THREE.Group();
    const colour = new THREE.Color(g.colour);
    if (g.triangles) {
      const tinted = new THREE.BufferGeometry();
      tinted.setAttribute('position', new THREE.BufferAttribute(decode(g.triangles, Float32Array), 3));
      group.add(new THREE.Mesh(tinted, new THREE.MeshBasicMaterial({color: colour, side: THREE.DoubleSide,
        polygonOffset: true, polygonOffsetFactor: -1, polygonOffsetUnits: -2})));
    }
    for (const [key, width] of [['lines', g.width], ['normals', 2]]) {
      if (!g[key]) continue;
      const lines = new LineSegmentsGeometry();
      lines.setPositions(decode(g[key], Float32Array));
      group.add(new LineSegments2(lines, new LineMaterial({color: colour, linewidth: width})));
    }
    if (g.points) {
      const points = new THREE.BufferGeometry();
      points.setAttribute('position', new THREE.BufferAttribute(decode(g.points, Float32Array), 3));
      group.add(new THREE.Points(points, new THREE.PointsMaterial({color: colour, size: 10, sizeAttenuation: false})));
    }
    group.visible = g.shown;
    groups[`${g.section}:${g.code}`] = {group, code: g.code, camera: g.camera};
    scene.add(group);
  }

  const controls = new OrbitControls(camera, canvas);
  const radius = Math.max(vec(data.bounds[1]).distanceTo(vec(data.bounds[0])) / 2, 1e-6);
  function render() {
    const width = box.clientWidth, height = box.clientHeight;
    if (!width || !height) return;
    renderer.setSize(width, height, false);
    if (canvas.width !== renderer.domElement.width) canvas.width = renderer.domElement.width;
    if (canvas.height !== renderer.domElement.height) canvas.height = renderer.domElement.height;
    renderer.render(scene, camera);
    context.drawImage(renderer.domElement, 0, 0);
  }
  controls.addEventListener('change', render);
  const overview = overviewCamera(data.bounds);

  function look(view) {
    camera.position.fromArray(view.position);
    camera.up.fromArray(view.up || [0, 1, 0]);
    camera.fov = view.fov || 40;
    controls.target.fromArray(view.target);
    const distance = camera.position.distanceTo(controls.target);
    camera.far = distance + 4 * radius;
    camera.near = Math.max(camera.far / 10000, distance / 1000);
    camera.updateProjectionMatrix();
    controls.update();
    render();
  }
  // the findings rows of every section this view draws (a scene's models share one view)
  const rows = [];
  for (const section of data.sections) {
    for (const row of document.querySelectorAll(`#mesh-${section} tr[data-code]`)) {
      rows.push({row, key: `${section}:${row.dataset.code}`});
    }
  }
  const toggle = code => element.querySelector(`input[data-code="${code}"]`);
  function frame(code, section = data.sections[0]) {
    const key = `${section}:${code}`;
    const found = groups[key];
    if (!found || !found.camera) return false;
    found.group.visible = true;
    toggle(code).checked = true;
    rows.forEach(r => r.row.classList.toggle('framed', r.key === key));
    look(found.camera);
    return true;
  }
  for (const {row, key} of rows) {
    if (!groups[key] || !groups[key].camera) continue;
    row.title = 'frame these elements in the 3D view';
    row.addEventListener('click', () => {
      if (frame(groups[key].code, Number(key.split(':')[0]))) element.scrollIntoView({block: 'nearest'});
    });
  }
  for (const box of element.querySelectorAll('input[data-code]')) {
    box.addEventListener('change', () => {
      for (const g of Object.values(groups)) if (g.code === box.dataset.code) g.group.visible = box.checked;
      render();
    });
  }
  const whole = () => { rows.forEach(r => r.row.classList.remove('framed')); look(overview); };
  element.querySelector('button.overview').addEventListener('click', whole);
  canvas.addEventListener('dblclick', whole);
  new ResizeObserver(() => {
    if (!box.clientWidth || !box.clientHeight) return;
    camera.aspect = box.clientWidth / box.clientHeight;
    camera.updateProjectionMatrix();
    render();
  }).observe(box);
  look(overview);

  return {
    index, sections: data.sections, frame, overview: whole, render,
    // what a test needs to project points itself: the camera and where the canvas is
    state() {
      const rect = canvas.getBoundingClientRect();
      return {position: camera.position.toArray(), target: controls.target.toArray(),
        up: camera.up.toArray(), fov: camera.fov, aspect: camera.aspect,
        rect: {left: rect.left, top: rect.top, width: rect.width, height: rect.height},
        visible: Object.values(groups).reduce(
          (seen, g) => ({...seen, [g.code]: Boolean(seen[g.code]) || g.group.visible}), {})};
    },
  };
}

const views = [];
for (const element of document.querySelectorAll('.view[data-view]')) {
  try {
    views.push(makeView(element, Number(element.dataset.view)));
  } catch (error) {
    // no WebGL context (an old or locked-down browser): say so where the view would be
    element.querySelector('.canvas').outerHTML =
      '<p class="note">This browser could not start the 3D view (' + String(error.message || error)
      .replace(/[<&]/g, '') + '); the pictures below show the mesh.</p>';
  }
}
window.meshgenView = {ready: true, views};
