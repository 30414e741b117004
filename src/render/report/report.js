// hbal's run report: the run's series drawn as svg under one time cursor shared with the video;
// the pushes shaded and the controller switches marked. no library, no network.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const video = document.getElementById('video');
  const cursor = document.getElementById('cursor');
  const readout = document.getElementById('cursor-time');
  const colors = ['#0969da', '#cf222e', '#1a7f37', '#9a6700', '#8250df', '#bf3989', '#1b7c83',
                  '#57606a'];
  const svgNs = 'http://www.w3.org/2000/svg';
  const times = data.rows.map((row) => row[0]);
  const duration = data.duration > 0 ? data.duration : (times[times.length - 1] || 1);
  const charts = [];

  function columnsMatching(pattern) {
    return data.columns.filter((name) => pattern.test(name));
  }
  function element(name, attributes, parent) {
    const node = document.createElementNS(svgNs, name);
    for (const key in attributes) node.setAttribute(key, attributes[key]);
    if (parent) parent.appendChild(node);
    return node;
  }
  // a bound's label in the 48 pixels left of a chart
  function short(value) {
    const size = Math.abs(value);
    return size !== 0 && (size < 1e-2 || size >= 1e4) ? value.toExponential(1)
                                                       : value.toPrecision(3);
  }
  // the row at or before time t
  function rowAt(t) {
    let low = 0, high = times.length - 1;
    while (low < high) {
      const middle = (low + high + 1) >> 1;
      if (times[middle] <= t) low = middle; else high = middle - 1;
    }
    return low;
  }

  function drawChart(title, names, unit) {
    if (names.length === 0 || times.length === 0) return;
    const indices = names.map((name) => data.columns.indexOf(name));
    const width = 600, height = 220, left = 52, right = 8, top = 8, bottom = 24;
    let low = Infinity, high = -Infinity;
    for (const row of data.rows) {
      for (const i of indices) {
        if (Number.isFinite(row[i])) { low = Math.min(low, row[i]); high = Math.max(high, row[i]); }
      }
    }
    if (!(high > low)) { high = low + 1; low -= 1; }
    const x = (t) => left + (width - left - right) * t / duration;
    const y = (v) => top + (height - top - bottom) * (high - v) / (high - low);
    const box = document.createElement('div');
    box.className = 'chart';
    box.innerHTML = '<h3></h3><div class="legend"></div><div class="values"></div>';
    box.querySelector('h3').textContent = title + (unit ? ' (' + unit + ')' : '');
    const svg = element('svg', {viewBox: '0 0 ' + width + ' ' + height, width: width,
                                height: height, role: 'img'});
    for (const [start, end] of data.pushes) {
      element('rect', {x: x(start), y: top, width: Math.max(1, x(end) - x(start)),
                       height: height - top - bottom, fill: '#ffd8b5', class: 'push'}, svg);
    }
    for (const t of data.switches) {
      element('line', {x1: x(t), x2: x(t), y1: top, y2: height - bottom, stroke: '#8250df',
                       'stroke-dasharray': '4 3', class: 'switch'}, svg);
    }
    element('rect', {x: left, y: top, width: width - left - right, height: height - top - bottom,
                     fill: 'none', stroke: '#d0d7de'}, svg);
    const label = (text, attributes) => { element('text', attributes, svg).textContent = text; };
    label(short(high), {x: left - 4, y: top + 10, 'text-anchor': 'end', 'font-size': 11});
    label(short(low), {x: left - 4, y: height - bottom, 'text-anchor': 'end', 'font-size': 11});
    for (const t of [0, duration / 2, duration]) {
      label(t.toFixed(2) + ' s', {x: x(t), y: height - 6, 'text-anchor': 'middle',
                                  'font-size': 11});
    }
    const legend = box.querySelector('.legend');
    indices.forEach((column, n) => {
      const points = data.rows.filter((row) => Number.isFinite(row[column]))
                         .map((row) => x(row[0]).toFixed(1) + ',' + y(row[column]).toFixed(1));
      element('polyline', {points: points.join(' '), fill: 'none',
                           stroke: colors[n % colors.length], 'stroke-width': 1.5}, svg);
      const key = document.createElement('span');
      key.style.color = colors[n % colors.length];
      key.textContent = '\u25a0 ' + names[n] + ' ';
      legend.appendChild(key);
    });
    const line = element('line', {x1: x(0), x2: x(0), y1: top, y2: height - bottom,
                                  stroke: '#1f2328', 'stroke-width': 1.5, class: 'cursor-line'},
                         svg);
    svg.addEventListener('click', (event) => {
      const bounds = svg.getBoundingClientRect();
      const fraction = ((event.clientX - bounds.left) * width / bounds.width - left) /
                       (width - left - right);
      setTime(Math.min(duration, Math.max(0, fraction * duration)));
    });
    box.insertBefore(svg, box.querySelector('.values'));
    document.getElementById('charts').appendChild(box);
    charts.push({names: names, indices: indices, line: line, x: x,
                 values: box.querySelector('.values')});
  }

  function setTime(t, fromVideo) {
    cursor.value = t;
    readout.textContent = t.toFixed(3) + ' s';
    const row = data.rows[rowAt(t)];
    for (const chart of charts) {
      chart.line.setAttribute('x1', chart.x(t));
      chart.line.setAttribute('x2', chart.x(t));
      chart.values.textContent = chart.names.map((name, n) =>
          name + ' ' + (row && row[chart.indices[n]] !== null
                            ? Number(row[chart.indices[n]]).toPrecision(4) : 'nan')).join('  ');
    }
    if (video && !fromVideo && Math.abs(video.currentTime - t) > 1e-3) video.currentTime = t;
  }

  drawChart('reduced coordinates q', columnsMatching(/^q[0-9]+$/), '');
  drawChart('COM and capture point', columnsMatching(/^(com_x|com_y|xi_x|xi_y)$/), 'm');
  drawChart('vertical foot forces', columnsMatching(/^fz_/), 'N');
  cursor.max = duration;
  cursor.addEventListener('input', () => setTime(Number(cursor.value)));
  if (video) video.addEventListener('timeupdate', () => setTime(video.currentTime, true));
  setTime(0, true);
})();
