// rrrt view's page: the scene of the JSON block drawn with three.js, the
// path as an animation under a slider, orbit and zoom with the mouse
// (OrbitControls). URL options after '#' or '?', joined by '&':
//   t=F      the slider at fraction F (0 start, 1 goal) when the page opens
//   bench=S  draw continuously for S seconds (the camera turning, the robot
//            moving) and report the frame rate in window.rrrtBench and the title
//   translucent=1  see-through obstacles (the checkbox; default: the page's)
//   aa=0     no antialiasing (multisampling costs a software renderer half
//            its frame rate; a GPU, nothing)
// The camera is a function of the scene alone (and the window's size), so
// screenshots of one file are comparable.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('rrrt-scene').textContent);

  function buffer(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a.buffer;
  }
  function floats(b64) { return new Float32Array(buffer(b64)); }
  function ints(b64) { return new Int32Array(buffer(b64)); }
  function options() {
    var out = {}, text = (location.search.slice(1) + '&' + location.hash.slice(1)).split('&');
    text.forEach(function (kv) {
      if (!kv) return;
      var i = kv.indexOf('=');
      out[decodeURIComponent(i < 0 ? kv : kv.slice(0, i))] = i < 0 ? '' : decodeURIComponent(kv.slice(i + 1));
    });
    return out;
  }
  var opts = options();

  var view = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({antialias: opts.aa !== '0', preserveDrawingBuffer: true});
  renderer.setPixelRatio(1);
  renderer.setClearColor(0xffffff, 1);
  renderer.setSize(view.clientWidth, view.clientHeight);
  view.appendChild(renderer.domElement);
  document.getElementById('name').textContent = data.name;

  var scene = new THREE.Scene();
  var palette = {
    obstacle: [0.74, 0.76, 0.80], start: [0.00, 0.62, 0.45], goal: [0.84, 0.37, 0.00], path: [0.00, 0.45, 0.70],
    robot: [0.34, 0.71, 0.91], edge: [0.35, 0.35, 0.38],
    tags: [[0.10, 0.10, 0.12], [0.90, 0.62, 0.00], [0.80, 0.47, 0.65], [0.00, 0.45, 0.70]], other: [0.55, 0.55, 0.55]
  };
  function color(c) { return new THREE.Color(c[0], c[1], c[2]); }
  function soup(positions) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.computeVertexNormals();  // a soup: three corners a face, so face normals
    return g;
  }
  function surface(c) { return new THREE.MeshLambertMaterial({color: color(c), side: THREE.DoubleSide}); }
  function place(mesh, pose) {
    mesh.position.set(pose[0], pose[1], pose[2]);
    mesh.quaternion.set(pose[3], pose[4], pose[5], pose[6]).normalize();
  }

  // One merged buffer for every obstacle: one draw call whatever their number.
  var obstacles = surface(palette.obstacle);
  if (data.obstacles) scene.add(new THREE.Mesh(soup(floats(data.obstacles)), obstacles));
  // See-through: drawn last, blended, hiding nothing (rrrt render --translucent).
  function setTranslucent(on) {
    obstacles.transparent = on;
    obstacles.opacity = on ? 0.35 : 1;
    obstacles.depthWrite = !on;
    obstacles.needsUpdate = true;
    document.getElementById('translucent').checked = on;
  }
  setTranslucent(opts.translucent !== undefined ? opts.translucent !== '0' : data.translucent);
  var robotGeometry = soup(floats(data.robot));
  var start = new THREE.Mesh(robotGeometry, surface(palette.start));
  var goal = new THREE.Mesh(robotGeometry, surface(palette.goal));
  var moving = new THREE.Mesh(robotGeometry, surface(palette.robot));
  // Drawn over the start and goal robots where it coincides with them.
  moving.material.polygonOffset = true;
  moving.material.polygonOffsetFactor = -1;
  moving.material.polygonOffsetUnits = -4;
  place(start, data.start);
  place(goal, data.goal);
  scene.add(start, goal);

  var path = data.path ? floats(data.path) : new Float32Array(0);
  var lengths = data.path ? floats(data.path_length) : new Float32Array(0);
  var poses = path.length / 7;
  if (poses > 0) {
    var line = new Float32Array(poses * 3);
    for (var i = 0; i < poses; ++i) line.set(path.subarray(7 * i, 7 * i + 3), 3 * i);
    var lineGeometry = new THREE.BufferGeometry();
    lineGeometry.setAttribute('position', new THREE.BufferAttribute(line, 3));
    scene.add(new THREE.Line(lineGeometry, new THREE.LineBasicMaterial({color: color(palette.path)})));
    scene.add(moving);
  }

  if (data.tree) {
    var at = floats(data.tree.positions), parents = ints(data.tree.parents), tags = ints(data.tree.tags);
    var nodeColors = new Float32Array(at.length), ends = [], endColors = [];
    for (var n = 0; n < parents.length; ++n) {
      var c = palette.tags[tags[n]] || palette.other;
      nodeColors.set(c, 3 * n);
      if (parents[n] < 0) continue;
      var p = parents[n];
      ends.push(at[3 * p], at[3 * p + 1], at[3 * p + 2], at[3 * n], at[3 * n + 1], at[3 * n + 2]);
      endColors.push(c[0], c[1], c[2], c[0], c[1], c[2]);
    }
    var edges = new THREE.BufferGeometry();
    edges.setAttribute('position', new THREE.BufferAttribute(new Float32Array(ends), 3));
    edges.setAttribute('color', new THREE.BufferAttribute(new Float32Array(endColors), 3));
    scene.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors})));
    var nodes = new THREE.BufferGeometry();
    nodes.setAttribute('position', new THREE.BufferAttribute(at, 3));
    nodes.setAttribute('color', new THREE.BufferAttribute(nodeColors, 3));
    scene.add(new THREE.Points(nodes, new THREE.PointsMaterial({size: 3, sizeAttenuation: false,
                                                                vertexColors: THREE.VertexColors})));
  }

  // The camera of rrrt render (render/camera.h): azimuth about the up axis
  // u from e1 toward e2, elevation above the horizon, fitted to the bounds.
  var b = data.bounds, up = new THREE.Vector3().fromArray(data.up);
  var center = new THREE.Vector3((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
  var radius = Math.max(1e-9, 0.5 * Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]));
  var e1 = up.z ? new THREE.Vector3(1, 0, 0) : up.y ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(0, 1, 0);
  var e2 = new THREE.Vector3().crossVectors(up, e1);
  var az = data.camera.azimuth * Math.PI / 180, el = data.camera.elevation * Math.PI / 180;
  var direction = e1.clone().multiplyScalar(Math.cos(el) * Math.cos(az))
                    .addScaledVector(e2, Math.cos(el) * Math.sin(az)).addScaledVector(up, Math.sin(el));
  var camera = new THREE.PerspectiveCamera(data.camera.fov, 1, radius * 0.01, radius * 100);
  camera.up.copy(up);
  function fit() {
    var w = view.clientWidth, h = view.clientHeight, half = data.camera.fov * Math.PI / 360;
    camera.aspect = w / h;
    var fitHalf = Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
    // The bounding sphere of a box overstates what shows: 0.85 of its fit.
    camera.position.copy(center).addScaledVector(direction, 0.85 * radius / Math.sin(fitHalf));
    camera.lookAt(center);
    camera.updateProjectionMatrix();
    renderer.setSize(w, h);
  }
  fit();
  // Lights fixed to the camera, as rrrt render's: every view lit alike.
  scene.add(camera);
  scene.add(new THREE.AmbientLight(0xffffff, 0.42));
  var key = new THREE.DirectionalLight(0xffffff, 0.62);
  key.position.set(-0.45, 0.65, 0.62);
  var fill = new THREE.DirectionalLight(0xffffff, 0.30);
  fill.position.set(0.75, -0.15, 0.55);
  camera.add(key, fill);

  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.update();

  var slider = document.getElementById('slider'), label = document.getElementById('label');
  var pending = false;
  function draw() { renderer.render(scene, camera); }
  function redraw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(function () { pending = false; draw(); });
  }
  // The pose at fraction u of the path's DISP length: linear in position,
  // slerp in rotation within a segment (the local planner's motion).
  function setFraction(u) {
    u = Math.min(1, Math.max(0, u));
    slider.value = Math.round(u * 1000);
    if (poses === 0) return;
    var s = u * lengths[poses - 1], k = 1;
    while (k < poses - 1 && lengths[k] < s) ++k;
    var len = poses > 1 ? lengths[k] - lengths[k - 1] : 0, t = len > 0 ? (s - lengths[k - 1]) / len : 0;
    if (poses === 1) { k = 0; t = 0; }
    var a = path.subarray(7 * Math.max(0, k - 1), 7 * Math.max(0, k - 1) + 7), c = path.subarray(7 * k, 7 * k + 7);
    moving.position.set(a[0] + t * (c[0] - a[0]), a[1] + t * (c[1] - a[1]), a[2] + t * (c[2] - a[2]));
    var qa = new THREE.Quaternion(a[3], a[4], a[5], a[6]).normalize();
    moving.quaternion.copy(qa).slerp(new THREE.Quaternion(c[3], c[4], c[5], c[6]).normalize(), t);
    label.textContent = 'DISP ' + s.toPrecision(4) + ' of ' + lengths[poses - 1].toPrecision(4);
  }
  slider.addEventListener('input', function () { setFraction(slider.value / 1000); redraw(); });
  document.getElementById('translucent').addEventListener('change', function (e) {
    setTranslucent(e.target.checked);
    redraw();
  });
  controls.addEventListener('change', redraw);
  window.addEventListener('resize', function () { fit(); redraw(); });

  var playing = false, last = 0;
  var playButton = document.getElementById('play');
  function step(now) {
    if (!playing) return;
    var u = slider.value / 1000 + (last ? (now - last) / 1000 / data.play_seconds : 0);
    last = now;
    if (u >= 1) { u = 1; playing = false; playButton.textContent = 'play'; }
    setFraction(u);
    draw();
    if (playing) requestAnimationFrame(step);
  }
  playButton.addEventListener('click', function () {
    playing = !playing;
    playButton.textContent = playing ? 'pause' : 'play';
    if (playing && slider.value >= 1000) setFraction(0);
    last = 0;
    if (playing) requestAnimationFrame(step);
  });

  // Where the moving robot is drawn: its projected vertex bounds, pixels of
  // the canvas (x right, y down), for tests.
  function robotScreenBox() {
    var v = new THREE.Vector3(), box = [Infinity, Infinity, -Infinity, -Infinity], pos = robotGeometry.attributes.position;
    moving.updateMatrixWorld();
    for (var i = 0; i < pos.count; ++i) {
      v.fromBufferAttribute(pos, i).applyMatrix4(moving.matrixWorld).project(camera);
      var x = (v.x + 1) / 2 * view.clientWidth, y = (1 - v.y) / 2 * view.clientHeight;
      box = [Math.min(box[0], x), Math.min(box[1], y), Math.max(box[2], x), Math.max(box[3], y)];
    }
    return box;
  }

  // Frames drawn per second over `seconds`, counted after a few warm-up
  // frames (the first ones compile shaders and upload buffers).
  function bench(seconds) {
    var warmup = 5, frames = 0, first = 0;
    function tick(now) {
      if (warmup > 0) {
        --warmup;
      } else if (!first) {
        first = now;
      } else {
        ++frames;
      }
      var elapsed = first ? (now - first) / 1000 : 0;
      if (elapsed >= seconds) {
        window.rrrtBench = {fps: frames / elapsed, frames: frames, seconds: elapsed, triangles: data.triangles};
        document.title = 'rrrt bench fps=' + window.rrrtBench.fps.toFixed(2);
        return;
      }
      camera.position.sub(center).applyAxisAngle(up, 0.01).add(center);
      camera.lookAt(center);
      setFraction((elapsed / seconds) % 1);
      draw();
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
  }

  setFraction(opts.t !== undefined ? Number(opts.t) || 0 : 0);
  draw();
  window.rrrtViewer = {ready: true, setFraction: function (u) { setFraction(u); draw(); }, robotScreenBox: robotScreenBox};
  if (opts.bench !== undefined) bench(Number(opts.bench) || 3);
})();
