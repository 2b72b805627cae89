// hyperarc report: the 3D viewer of a CAD product, drawn with three.js.
// three.js is inlined in the page as two plain-text script elements (its core and module
// builds); they are turned into blob: modules here, so the page loads nothing from the
// network and still opens from a file. The scene (meshes, colours, timelines) comes from the
// JSON island "viewer-data", computed by hyperarc.report.viewer.
(function () {
  "use strict";
  var host = document.getElementById("viewer3d");
  var dataElement = document.getElementById("viewer-data");
  if (!host || !dataElement) { return; }
  var data = JSON.parse(dataElement.textContent);
  var notice = document.getElementById("viewer3d-note");

  function say(text) {
    notice.textContent = text;
    notice.hidden = false;
    document.getElementById("viewer3d-body").hidden = true;
  }
  var core = document.getElementById("three-core");
  var module = document.getElementById("three-module");
  if (!core || !module) {
    say("The 3D viewer is not available: this installation of hyperarc has no bundled three.js " +
        "(scripts/setup.sh fetches it). The pictures below show the same plan.");
    return;
  }
  var coreUrl = URL.createObjectURL(new Blob([core.textContent], { type: "text/javascript" }));
  var moduleText = module.textContent.split("./three.core.min.js").join(coreUrl);
  var moduleUrl = URL.createObjectURL(new Blob([moduleText], { type: "text/javascript" }));
  import(moduleUrl).then(start, function (error) {
    say("The 3D viewer could not start three.js in this browser (" + error + ").");
  });

  function decode(text, Type) {
    var bytes = atob(text);
    var buffer = new ArrayBuffer(bytes.length);
    var view = new Uint8Array(buffer);
    for (var i = 0; i < bytes.length; i++) { view[i] = bytes.charCodeAt(i); }
    return new Type(buffer);
  }
  function el(tag, className, text) {
    var e = document.createElement(tag);
    if (className) { e.className = className; }
    if (text !== undefined) { e.textContent = text; }
    return e;
  }

  function start(THREE) {
    var renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      say("The 3D viewer needs WebGL, which this browser does not offer. The pictures below show the same plan.");
      return;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xfcfcfb, 1);
    host.appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    var camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 1.6));
    var lamp = new THREE.DirectionalLight(0xffffff, 1.8);
    lamp.position.set(0.4, 0.8, 1.0);
    camera.add(lamp);
    scene.add(camera);

    // ------------------------------------------------------------ parts
    var meshes = data.parts.map(function (part, index) {
      var geometry = new THREE.BufferGeometry();
      geometry.setAttribute("position", new THREE.BufferAttribute(decode(part.positions, Float32Array), 3));
      geometry.setIndex(new THREE.BufferAttribute(decode(part.indices, Uint32Array), 1));
      geometry.computeBoundingBox();
      var material = new THREE.MeshPhongMaterial({ color: part.colour, flatShading: true, shininess: 25 });
      var mesh = new THREE.Mesh(geometry, material);
      mesh.userData.index = index;
      scene.add(mesh);
      return mesh;
    });
    // The view is fitted to the assembled product, widened towards the exploded layout so
    // that a part taken off mostly stays in the picture.
    var box = new THREE.Box3(), spread = new THREE.Box3();
    meshes.forEach(function (m) { box.union(m.geometry.boundingBox); });
    spread.copy(box);
    data.exploded.forEach(function (offset, i) {
      spread.union(meshes[i].geometry.boundingBox.clone().translate(new THREE.Vector3().fromArray(offset)));
    });
    var centre = box.getCenter(new THREE.Vector3()).lerp(spread.getCenter(new THREE.Vector3()), 0.5);
    var radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2,
      0.75 * spread.getSize(new THREE.Vector3()).length() / 2) || 1;
    camera.near = radius / 100;
    camera.far = radius * 100;

    // ------------------------------------------------------------ camera: orbit, zoom, pan
    var orbit = { theta: -0.9, phi: 1.1, distance: radius * 2.9, target: centre.clone() };
    var dirty = true;
    function placeCamera() {
      var s = Math.sin(orbit.phi);
      var offset = new THREE.Vector3(s * Math.cos(orbit.theta), s * Math.sin(orbit.theta), Math.cos(orbit.phi));
      camera.up.set(0, 0, 1);
      camera.position.copy(orbit.target).addScaledVector(offset, orbit.distance);
      camera.lookAt(orbit.target);
      camera.updateMatrixWorld();
      dirty = true;
    }
    function resize() {
      var width = host.clientWidth || 800, height = host.clientHeight || 560;
      renderer.setSize(width, height, false);
      renderer.domElement.style.width = width + "px";
      renderer.domElement.style.height = height + "px";
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      dirty = true;
    }
    function frame() {
      if (dirty) { renderer.render(scene, camera); dirty = false; }
      requestAnimationFrame(frame);
    }
    var canvas = renderer.domElement;
    var drag = null;
    canvas.addEventListener("contextmenu", function (event) { event.preventDefault(); });
    canvas.addEventListener("pointerdown", function (event) {
      canvas.setPointerCapture(event.pointerId);
      drag = { x: event.clientX, y: event.clientY, moved: false, pan: event.button !== 0 || event.shiftKey };
    });
    canvas.addEventListener("pointermove", function (event) {
      if (!drag) { hover(event); return; }
      var dx = event.clientX - drag.x, dy = event.clientY - drag.y;
      if (!drag.moved && Math.abs(dx) + Math.abs(dy) < 4) { return; }
      drag.moved = true;
      drag.x = event.clientX; drag.y = event.clientY;
      if (drag.pan) {
        var scale = 2 * orbit.distance * Math.tan(camera.fov * Math.PI / 360) / canvas.clientHeight;
        var right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
        var up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
        orbit.target.addScaledVector(right, -dx * scale).addScaledVector(up, dy * scale);
      } else {
        orbit.theta -= dx * 0.008;
        orbit.phi = Math.min(Math.max(orbit.phi - dy * 0.008, 0.05), Math.PI - 0.05);
      }
      placeCamera();
    });
    canvas.addEventListener("pointerup", function (event) {
      var click = drag && !drag.moved;
      drag = null;
      if (click) { var hit = pick(event); select(hit === null ? null : hit); }
    });
    canvas.addEventListener("wheel", function (event) {
      event.preventDefault();
      orbit.distance = Math.min(Math.max(orbit.distance * (event.deltaY > 0 ? 1.12 : 1 / 1.12), radius * 0.05), radius * 20);
      placeCamera();
    }, { passive: false });

    // ------------------------------------------------------------ picking and details
    var raycaster = new THREE.Raycaster();
    var tooltip = document.getElementById("viewer3d-tip");
    var info = document.getElementById("part-info");
    var selected = null, lit = [];
    function pick(event) {
      var rect = canvas.getBoundingClientRect();
      var pointer = new THREE.Vector2(
        (event.clientX - rect.left) / rect.width * 2 - 1,
        -(event.clientY - rect.top) / rect.height * 2 + 1);
      raycaster.setFromCamera(pointer, camera);
      var hits = raycaster.intersectObjects(meshes.filter(function (m) { return m.visible; }), false);
      return hits.length ? hits[0].object.userData.index : null;
    }
    function hover(event) {
      var hit = pick(event);
      if (hit === null) { tooltip.hidden = true; return; }
      var rect = host.getBoundingClientRect();
      tooltip.textContent = data.parts[hit].symbol + "  " + data.parts[hit].name;
      tooltip.style.left = (event.clientX - rect.left + 14) + "px";
      tooltip.style.top = (event.clientY - rect.top + 10) + "px";
      tooltip.hidden = false;
    }
    function glow() {
      meshes.forEach(function (m, i) {
        var on = i === selected || lit.indexOf(i) >= 0;
        m.material.emissive.setHex(i === selected ? 0x5a4000 : (on ? 0x505050 : 0x000000));
      });
      document.querySelectorAll("#part-legend li").forEach(function (li) {
        li.classList.toggle("selected", +li.dataset.part === selected);
        li.classList.toggle("moving", lit.indexOf(+li.dataset.part) >= 0);
      });
      dirty = true;
    }
    function select(index) {
      selected = index;
      glow();
      info.textContent = "";
      if (index === null) {
        info.appendChild(el("p", "hint", "Click a part (or its row in the legend) to see what touches it and what blocks it."));
        return;
      }
      var part = data.parts[index];
      info.appendChild(el("h3", null, part.name));
      if (part.members.length) { info.appendChild(el("p", "members", "group of " + part.members.join(", "))); }
      info.appendChild(el("p", "sym", "symbol " + part.symbol));
      info.appendChild(el("h4", null, "free to leave along"));
      info.appendChild(el("p", "dirs", part.free.length ? part.free.join(" ") : "none: another part blocks every direction"));
      var blocked = Object.keys(part.blocked);
      if (blocked.length) {
        info.appendChild(el("h4", null, "blocked"));
        var list = el("ul", "blocked");
        blocked.forEach(function (d) {
          list.appendChild(el("li", null, d + " by " + part.blocked[d].map(symbolName).join(", ")));
        });
        info.appendChild(list);
      }
      info.appendChild(el("h4", null, "contacts (" + part.contacts.length + ")"));
      var contacts = el("ul", "contacts");
      part.contacts.forEach(function (c) {
        contacts.appendChild(el("li", null, symbolName(c[0]) + (c[1] ? " (free: " + c[1] + ")" : "")));
      });
      if (!part.contacts.length) { contacts.appendChild(el("li", null, "none")); }
      info.appendChild(contacts);
    }
    var symbolOf = {};
    data.parts.forEach(function (p) { symbolOf[p.name] = p.symbol; });
    function symbolName(name) { return symbolOf[name] === name ? name : symbolOf[name] + " " + name; }

    var legend = document.getElementById("part-legend");
    data.parts.forEach(function (part, index) {
      var item = el("li");
      item.dataset.part = index;
      var swatch = el("span", "swatch");
      swatch.style.background = part.colour;
      item.appendChild(swatch);
      item.appendChild(el("span", "sym", part.symbol));
      var label = part.members.length ? part.name + " (" + part.members.join(", ") + ")" : part.name;
      item.appendChild(el("span", "name", label));
      item.title = label;
      item.addEventListener("click", function () { select(index); });
      legend.appendChild(item);
    });

    // ------------------------------------------------------------ timelines
    function setOffsets(offsets) {
      offsets.forEach(function (o, i) { meshes[i].position.set(o[0], o[1], o[2]); });
      dirty = true;
    }
    function mix(a, b, f) {
      return a.map(function (o, i) {
        return [o[0] + (b[i][0] - o[0]) * f, o[1] + (b[i][1] - o[1]) * f, o[2] + (b[i][2] - o[2]) * f];
      });
    }
    // Offsets at time t (0 .. moves.length) of a timeline, and the move under way.
    function at(moves, t) {
      if (!moves.length) { return { offsets: data.exploded.map(function () { return [0, 0, 0]; }), move: null }; }
      var k = Math.min(Math.floor(t), moves.length - 1);
      var f = Math.min(Math.max(t - k, 0), 1);
      var keys = moves[k].keys;
      var offsets = keys.length === 2 ? mix(keys[0], keys[1], f)
        : (f < 0.5 ? mix(keys[0], keys[1], 2 * f) : mix(keys[1], keys[2], 2 * f - 1));
      return { offsets: offsets, move: moves[k], k: k };
    }

    function player(prefix, moves, textOf) {
      var slider = document.getElementById(prefix + "-slider");
      var button = document.getElementById(prefix + "-play");
      var label = document.getElementById(prefix + "-text");
      var order = document.getElementById(prefix + "-order");
      if (!slider) { return null; }
      slider.max = moves.length;
      var timer = null;
      function show(t) {
        var reverse = order && order.value === "assembly";
        var state = at(moves, reverse ? moves.length - t : t);
        setOffsets(state.offsets);
        lit = state.move && t > 0 && t < moves.length ? state.move.moving : [];
        if (state.move && t >= moves.length) { lit = []; }
        glow();
        // The step under way; at a whole number, the step just finished.
        var number = Math.min(Math.max(Math.ceil(t - 1e-6), 1), moves.length);
        if (!moves.length) { label.textContent = "no operation"; return; }
        var move = reverse ? moves[moves.length - number] : moves[number - 1];
        label.textContent = "step " + number + " of " + moves.length + ": " + textOf(move, reverse);
        label.dataset.step = number;
      }
      function stop() { if (timer) { clearInterval(timer); timer = null; button.textContent = "play"; } }
      button.addEventListener("click", function () {
        if (timer) { stop(); return; }
        if (+slider.value >= moves.length) { slider.value = 0; }
        others(prefix);
        button.textContent = "pause";
        timer = setInterval(function () {
          var t = Math.min(+slider.value + 0.025, moves.length);
          slider.value = t;
          show(t);
          if (t >= moves.length) { stop(); }
        }, 30);
      });
      slider.addEventListener("input", function () { stop(); others(prefix); show(+slider.value); });
      if (order) { order.addEventListener("change", function () { slider.value = 0; show(0); }); }
      return { show: show, stop: stop, slider: slider, reset: function () { stop(); slider.value = 0; label.textContent = ""; } };
    }
    var players = {
      plan: player("plan", data.plan, function (move, reverse) { return reverse ? move.undo : move.text; }),
      repair: player("repair", data.repair, function (move) { return move.text; })
    };
    var explode = document.getElementById("explode-slider");
    function others(prefix) {
      Object.keys(players).forEach(function (name) {
        if (name !== prefix && players[name]) { players[name].reset(); }
      });
      if (prefix !== "explode") { explode.value = 0; }
    }
    explode.addEventListener("input", function () {
      others("explode");
      lit = [];
      var s = +explode.value;
      setOffsets(data.exploded.map(function (o) { return [o[0] * s, o[1] * s, o[2] * s]; }));
      glow();
    });
    document.getElementById("view-reset").addEventListener("click", function () {
      orbit.theta = -0.9; orbit.phi = 1.1; orbit.distance = radius * 2.9; orbit.target = centre.clone();
      placeCamera();
    });

    window.addEventListener("resize", resize);
    resize();
    placeCamera();
    select(null);
    frame();

    // For tests and scripts: the page's state and where a part is drawn.
    window.hyperarcViewer = {
      ready: true,
      parts: data.parts.length,
      select: select,
      selected: function () { return selected; },
      play: function (prefix, t) { var p = players[prefix]; others(prefix); p.slider.value = t; p.show(t); },
      render: function () { renderer.render(scene, camera); dirty = false; },
      // The canvas pixel (CSS px from the canvas's top left) of the centre of part i's box.
      partPixel: function (i) {
        var b = meshes[i].geometry.boundingBox.clone().translate(meshes[i].position);
        var p = b.getCenter(new THREE.Vector3()).project(camera);
        return [(p.x + 1) / 2 * canvas.clientWidth, (1 - p.y) / 2 * canvas.clientHeight];
      },
      partAt: function (x, y) {
        var rect = canvas.getBoundingClientRect();
        return pick({ clientX: rect.left + x, clientY: rect.top + y });
      }
    };
    host.dataset.ready = "true";
  }
})();
