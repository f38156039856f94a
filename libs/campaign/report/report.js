// aerie report: draws the charts of one run, a campaign or a bundle study
// from the JSON in #report-data, with Chart.js (Debian's libjs-chart.js,
// inlined into the page). docs/campaigns.md, "The report", lists them.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const main = document.getElementById('report');
  const charts = {};
  const palette = ['#1f6fd1', '#d1551f', '#2a9d5b', '#8a3fc7', '#c79a1f', '#1fa7b8', '#c7365f',
                   '#5b6475', '#7fb81f', '#b86b1f'];
  const colour = (i) => palette[i % palette.length];
  Chart.defaults.animation = false;
  Chart.defaults.maintainAspectRatio = false;
  Chart.defaults.font.size = 12;

  // A titled section with a canvas; returns the canvas.
  function section(id, title, note, square) {
    const s = document.createElement('section');
    s.id = id;
    const h = document.createElement('h2');
    h.textContent = title;
    s.appendChild(h);
    const box = document.createElement('div');
    box.className = square ? 'chart square' : 'chart';
    const canvas = document.createElement('canvas');
    canvas.id = id + '-canvas';
    box.appendChild(canvas);
    s.appendChild(box);
    if (note) {
      const p = document.createElement('p');
      p.className = 'note';
      p.textContent = note;
      s.appendChild(p);
    }
    main.appendChild(s);
    return canvas;
  }
  function axis(title, extra) {
    return Object.assign({ title: { display: true, text: title } }, extra || {});
  }
  function chart(id, canvas, config) {
    charts[id] = new Chart(canvas, config);
  }
  const fmt = (v, d) => (v === null || v === undefined ? '–' : Number(v).toFixed(d));

  // Touchdowns on the true-scale pad, with each cell's 2-sigma ellipse
  // (the paper's landing-accuracy figure, §8.1).
  function touchdowns() {
    const t = data.touchdowns;
    const half = data.pad_size_m / 2;
    let reach = half * 1.25;
    for (let i = 0; i < t.x.length; ++i) reach = Math.max(reach, Math.abs(t.x[i]) * 1.1, Math.abs(t.y[i]) * 1.1);
    const sets = [{
      label: 'pad (' + data.pad_size_m.toFixed(2) + ' m)', type: 'line',
      data: [[-half, -half], [half, -half], [half, half], [-half, half], [-half, -half]].map(([x, y]) => ({ x, y })),
      borderColor: '#1d2330', borderWidth: 1.5, pointRadius: 0, fill: false, showLine: true,
    }];
    data.cells.forEach((cell, c) => {
      const points = [];
      for (let i = 0; i < t.x.length; ++i) if (t.cell[i] === c) points.push({ x: t.x[i], y: t.y[i] });
      sets.push({ label: cell.label + ' touchdowns', data: points, backgroundColor: colour(c),
                  pointRadius: 3, aerieTouchdowns: true });
      const e = cell.stats.landing_error_2sigma;
      if (e) {
        const a = e.major_axis_deg * Math.PI / 180, ring = [];
        for (let k = 0; k <= 72; ++k) {
          const u = 2 * Math.PI * k / 72, px = e.major_m * Math.cos(u), py = e.minor_m * Math.sin(u);
          ring.push({ x: px * Math.cos(a) - py * Math.sin(a), y: px * Math.sin(a) + py * Math.cos(a) });
        }
        sets.push({ label: cell.label + ' 2σ ' + fmt(e.major_m, 3) + ' × ' + fmt(e.minor_m, 3) + ' m',
                    type: 'line', data: ring, borderColor: colour(c), borderDash: [5, 3],
                    pointRadius: 0, showLine: true, fill: false });
      }
    });
    chart('touchdowns', section('touchdowns', 'Touchdowns on the pad',
      'Where the body came to rest in the pad frame P (truth), x east and y north of the landing point, at true scale. Dashed: the 2σ ellipse of the touchdowns about the landing point.', true), {
      type: 'scatter', data: { datasets: sets },
      // No legend inside the canvas: the square canvas is then a square plot, at true scale.
      options: { plugins: { legend: { display: false } },
                 scales: { x: axis('x_P [m]', { min: -reach, max: reach }),
                           y: axis('y_P [m]', { min: -reach, max: reach }) } },
    });
    const legend = document.createElement('p');
    legend.className = 'legend';
    sets.forEach((d) => {
      const item = document.createElement('span');
      item.textContent = (d.type === 'line' ? (d.borderDash ? '┄ ' : '─ ') : '● ') + d.label;
      item.style.color = d.borderColor || d.backgroundColor;
      legend.appendChild(item);
    });
    document.getElementById('touchdowns').insertBefore(legend, document.querySelector('#touchdowns p.note'));
    return t.x.length;
  }

  function errorsOf(c) {
    const t = data.touchdowns, e = [];
    for (let i = 0; i < t.error.length; ++i) if (c === undefined || t.cell[i] === c) e.push(t.error[i]);
    return e.sort((a, b) => a - b);
  }

  function histogram() {
    const all = errorsOf();
    const top = Math.max(0.05, all.length ? all[all.length - 1] : 0);
    const bins = 20, width = top / bins;
    const sets = data.cells.map((cell, c) => {
      const counts = new Array(bins).fill(0);
      for (const e of errorsOf(c)) counts[Math.min(bins - 1, Math.floor(e / width))] += 1;
      return { label: cell.label, data: counts, backgroundColor: colour(c) };
    });
    const labels = [...Array(bins).keys()].map((k) => ((k + 0.5) * width).toFixed(3));
    chart('histogram', section('histogram', 'Landing error: histogram',
      'Horizontal distance of each touchdown from the landing point, in ' + bins + ' bins of ' + (width * 100).toFixed(1) + ' cm.'), {
      type: 'bar', data: { labels, datasets: sets },
      options: { scales: { x: axis('error [m] (bin centre)', { stacked: true }), y: axis('touchdowns', { stacked: true, beginAtZero: true }) } },
    });
  }

  function cdf() {
    const sets = data.cells.map((cell, c) => {
      const e = errorsOf(c);
      return { label: cell.label, data: e.map((v, i) => ({ x: v, y: (i + 1) / e.length })),
               borderColor: colour(c), backgroundColor: colour(c), stepped: true, pointRadius: 0, showLine: true };
    });
    chart('cdf', section('cdf', 'Landing error: cumulative distribution', 'Fraction of the touchdowns within each error.'), {
      type: 'scatter', data: { datasets: sets },
      options: { scales: { x: axis('error [m]', { beginAtZero: true }), y: axis('fraction of touchdowns', { min: 0, max: 1 }) } },
    });
  }

  // The error against each swept key; without a sweep, against the mean wind.
  function errorAgainst() {
    const t = data.touchdowns;
    const keys = data.sweep_keys.length ? data.sweep_keys : ['wind.mean_kmh'];
    keys.forEach((key, k) => {
      const values = data.sweep_keys.length ? t.sweep.map((v) => v[k]) : t.x.map(() => String(data.wind_kmh));
      const numeric = values.every((v) => v !== '' && !isNaN(Number(v)));
      const categories = [...new Set(values)];
      const points = values.map((v, i) => ({ x: numeric ? Number(v) : categories.indexOf(v), y: t.error[i] }));
      const x = numeric ? axis(key) : axis(key, { ticks: { stepSize: 1, callback: (i) => categories[i] }, min: -0.5, max: categories.length - 0.5 });
      chart('error-vs-' + k, section('error-vs-' + k, 'Landing error against ' + key,
        data.sweep_keys.length ? 'Each touchdown at its run\'s value of the swept key.' : 'Each touchdown at the run\'s mean wind (no key was swept).'), {
        type: 'scatter', data: { datasets: [{ label: 'touchdowns', data: points, backgroundColor: colour(0), pointRadius: 3 }] },
        options: { scales: { x, y: axis('error [m]', { beginAtZero: true }) } },
      });
    });
  }

  function onPadRate() {
    const labels = data.cells.map((c) => c.label);
    const ci = data.cells.map((c) => c.stats.on_pad_rate_ci95 || [0, 0]);
    const rate = data.cells.map((c) => (c.stats.on_pad_rate === null ? null : c.stats.on_pad_rate));
    chart('on-pad-rate', section('on-pad-rate', 'On-pad rate per cell',
      'Flights that ended on the charging surface, of the flights that ended; the bar spans the 95 % Wilson interval.'), {
      type: 'bar',
      data: { labels, datasets: [
        { label: '95 % interval', data: ci, backgroundColor: 'rgba(31,111,209,0.25)', borderColor: colour(0), borderWidth: 1 },
        { label: 'on-pad rate', type: 'line', data: rate, borderColor: '#1d2330', backgroundColor: '#1d2330', showLine: false, pointRadius: 5 },
      ] },
      options: { scales: { y: axis('rate', { min: 0, max: 1 }) } },
    });
  }

  function battery() {
    const b = data.battery;
    if (!b) return;
    chart('battery', section('battery', 'State of charge over the run', b.label), {
      type: 'scatter',
      data: { datasets: [{ label: 'state of charge', data: b.t_h.map((t, i) => ({ x: t, y: b.soc[i] * 100 })),
                           borderColor: colour(2), backgroundColor: colour(2), showLine: true, pointRadius: 0, borderWidth: 1.2 }] },
      options: { scales: { x: axis('simulated time [h]', { beginAtZero: true }), y: axis('state of charge [%]', { min: 0, max: 100 }) } },
    });
  }

  function timeInState() {
    const entries = Object.entries(data.time_in_state_h).sort((a, b) => b[1] - a[1]);
    chart('time-in-state', section('time-in-state', 'Time in each master state',
      'Simulated hours in each state of the master state machine' + (data.kind === 'campaign' ? ', over every run.' : '.')), {
      type: 'bar',
      data: { labels: entries.map((e) => e[0]), datasets: [{ label: 'hours', data: entries.map((e) => e[1]), backgroundColor: colour(3) }] },
      options: { indexAxis: 'y', scales: { x: axis('simulated time [h]', { beginAtZero: true }) } },
    });
  }

  // Our figures beside the paper's (Malyuta et al. 2019, §8.1 and §8.2).
  function paper() {
    const p = data.paper, tot = data.totals;
    const labels = data.cells.map((c) => c.label).concat(['paper, SITL on the true state', 'paper, outdoors']);
    const major = data.cells.map((c) => (c.stats.landing_error_2sigma ? c.stats.landing_error_2sigma.major_m : null)).concat([p.sitl_2sigma_m[0], p.outdoor_2sigma_m[0]]);
    const minor = data.cells.map((c) => (c.stats.landing_error_2sigma ? c.stats.landing_error_2sigma.minor_m : null)).concat([p.sitl_2sigma_m[1], p.outdoor_2sigma_m[1]]);
    const canvas = section('paper', 'Against the paper', null);
    chart('paper', canvas, {
      type: 'bar',
      data: { labels, datasets: [{ label: '2σ major axis [m]', data: major, backgroundColor: colour(0) },
                                 { label: '2σ minor axis [m]', data: minor, backgroundColor: colour(1) }] },
      options: { scales: { y: axis('2σ landing error [m]', { beginAtZero: true }) } },
    });
    const table = document.createElement('table');
    const perFour = tot.sim_h > 0 ? tot.flights / tot.sim_h * 4 : null;
    const rows = [
      ['', 'here', 'paper'],
      ['2σ landing error [m]', data.cells.map((c) => (c.stats.landing_error_2sigma ? fmt(c.stats.landing_error_2sigma.major_m, 3) + ' × ' + fmt(c.stats.landing_error_2sigma.minor_m, 3) : '–')).join(', '),
       p.sitl_2sigma_m.join(' × ') + ' (SITL), ' + p.outdoor_2sigma_m.join(' × ') + ' (outdoors)'],
      ['flights per 4 h', fmt(perFour, 1), String(p.flights_in_4h)],
      ['time collecting data', fmt(tot.data_fraction * 100, 1) + ' %', '~' + p.data_fraction_pct + ' %'],
      ['landings on the pad', tot.on_pad + ' of ' + tot.landings, '–'],
    ];
    rows.forEach((r, i) => {
      const tr = document.createElement('tr');
      r.forEach((cell, j) => {
        const td = document.createElement(i === 0 ? 'th' : 'td');
        td.textContent = cell;
        if (j > 0 && i > 0) td.className = 'num';
        tr.appendChild(td);
      });
      table.appendChild(tr);
    });
    document.getElementById('paper').appendChild(table);
  }

  // The bundle study (paper §8.1.1): detection and pose noise against height.
  function study() {
    const series = [
      ['detected', 'detected_fraction', 'Detected fraction of the renders', 'fraction', 1],
      ['height', 'height_std_m', 'Height noise (1σ)', 'σ [cm]', 100],
      ['lateral', 'lateral_std_m', 'Lateral noise (1σ)', 'σ [cm]', 100],
      ['yaw', 'yaw_std_deg', 'Yaw noise (1σ)', 'σ [deg]', 1],
    ];
    for (const [id, key, title, unit, scale] of series) {
      const sets = data.study.map((b, i) => ({
        label: b.name, data: b.height_m.map((h, k) => ({ x: h, y: b[key][k] === null ? null : b[key][k] * scale })),
        borderColor: colour(i), backgroundColor: colour(i), showLine: true, pointRadius: 2,
      }));
      // The spreads span three decades from 1 m to the edge of detection: a log axis.
      const y = id === 'detected' ? axis(unit, { min: 0, max: 1 }) : axis(unit + ' (log scale)', { type: 'logarithmic' });
      chart('study-' + id, section('study-' + id, title, 'Camera straight down above the landing point; noisy renders per height.'), {
        type: 'scatter', data: { datasets: sets },
        options: { scales: { x: axis('height above the pad [m]', { beginAtZero: true }), y } },
      });
    }
  }

  let points = 0;
  if (data.kind === 'bundle_study') {
    study();
  } else {
    points = touchdowns();
    histogram();
    cdf();
    errorAgainst();
    onPadRate();
    battery();
    timeInState();
    paper();
  }
  window.aerieReport = { charts, touchdownPoints: points };
})();
