(function () {
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const slider = document.getElementById('theta-slider');
  const label = document.getElementById('slice-label');
  const summary = document.getElementById('slice-summary');
  const slicesSvg = document.getElementById('slices');
  const object = document.getElementById('object');
  const w = data.world;
  function px(x, y) { return [w.left + (x - w.xmin) * w.scale, w.top + (w.ymax - y) * w.scale]; }
  function place(x, y, theta) {
    const r = px(w.ref[0], w.ref[1]);
    const p = px(x, y);
    object.setAttribute('transform', 'translate(' + (p[0] - r[0]) + ' ' + (p[1] - r[1]) + ') rotate(' +
      (-theta * 180 / Math.PI) + ' ' + r[0] + ' ' + r[1] + ')');
  }
  // One slice view at a time: `id` shown, `shown` recorded on the panel (the tests read it).
  function display(id, shown, text, what) {
    for (const g of slicesSvg.querySelectorAll('g.slice-view')) g.style.display = 'none';
    document.getElementById(id).style.display = '';
    slicesSvg.setAttribute('data-shown', shown);
    label.textContent = text;
    summary.textContent = what;
  }
  function show(k) {
    const stop = data.stops[k];
    display('slice-' + k, String(k), '\u03b8 = ' + stop.degrees.toFixed(3) + '\u00b0: ' + stop.label, stop.summary);
    place(w.ref[0], w.ref[1], stop.theta);
  }
  slider.addEventListener('input', function () { stopAnimation(); show(Number(slider.value)); });
  let playing = false, started = 0, offset = 0, frame = 0;
  const poses = data.witness || [];
  const timeSlider = document.getElementById('witness-time');
  const playButton = document.getElementById('play');
  const witnessLabel = document.getElementById('witness-label');
  // Leg durations in proportion to the distance travelled by the object's farthest point.
  const legs = [];
  let total = 0;
  for (let i = 0; i + 1 < poses.length; ++i) {
    const a = poses[i], b = poses[i + 1];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]) + w.rho * Math.abs(b[2] - a[2]) + 1e-12;
    legs.push(len);
    total += len;
  }
  function poseAt(s) {
    let t = s * total;
    for (let i = 0; i < legs.length; ++i) {
      if (t <= legs[i] || i + 1 === legs.length) {
        const u = Math.min(1, Math.max(0, t / legs[i]));
        const a = poses[i], b = poses[i + 1];
        return [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), i];
      }
      t -= legs[i];
    }
    return poses[0].concat([0]);
  }
  const witnessSlices = data.witness_slices || [];
  function followSlice(theta) {
    if (!witnessSlices.length) return;
    let best = 0, gap = Infinity;
    for (let k = 0; k < witnessSlices.length; ++k) {
      const d = Math.abs(witnessSlices[k].theta - theta);
      if (d < gap) { gap = d; best = k; }
    }
    display('witness-slice-' + best, 'w' + best, '\u03b8 = ' + (witnessSlices[best].theta * 180 / Math.PI).toFixed(3) +
      '\u00b0: the slice at the witness\'s orientation nearest its current one', witnessSlices[best].summary);
  }
  function showPose(s) {
    const p = poseAt(s);
    place(p[0], p[1], p[2]);
    followSlice(p[2]);
    witnessLabel.textContent = 'leg ' + (p[3] + 1) + ' of ' + legs.length + ', \u03b8 = ' +
      (p[2] * 180 / Math.PI).toFixed(2) + '\u00b0';
    if (timeSlider) timeSlider.value = String(Math.round(s * 1000));
  }
  function tick(now) {
    if (!playing) return;
    const s = Math.min(1, offset + (now - started) / data.animation_ms);
    showPose(s);
    if (s >= 1) { playing = false; playButton.textContent = 'Play'; offset = 0; return; }
    frame = requestAnimationFrame(tick);
  }
  function stopAnimation() {
    if (!playButton || !playing) return;
    playing = false;
    cancelAnimationFrame(frame);
    playButton.textContent = 'Play';
    offset = Number(timeSlider.value) / 1000;
  }
  if (playButton && poses.length > 1) {
    playButton.addEventListener('click', function () {
      if (playing) { stopAnimation(); return; }
      playing = true;
      playButton.textContent = 'Pause';
      if (offset >= 1) offset = 0;
      started = performance.now();
      frame = requestAnimationFrame(tick);
    });
    timeSlider.addEventListener('input', function () {
      stopAnimation();
      offset = Number(timeSlider.value) / 1000;
      showPose(offset);
    });
  }
  show(Number(slider.value));
})();
