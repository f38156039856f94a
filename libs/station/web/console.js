// The operator's console of the aerie landing station (docs/station.md).
// Everything comes from the station's own API (v1) with the operator's
// bearer token; the charts are Chart.js (Debian's libjs-chart.js), served
// by the station at /vendor/chart.js. No data is kept but the token, in
// this tab's sessionStorage.
'use strict';

(() => {
  const POLL_MS = 2000;
  const THUMBNAILS_PER_FLIGHT = 48;
  const TOKEN_KEY = 'aerie.operator-token';
  const $ = (id) => document.getElementById(id);

  let token = sessionStorage.getItem(TOKEN_KEY);
  // A link of the form /#token=... signs in; the token leaves the address bar.
  if (location.hash.startsWith('#token=')) {
    token = decodeURIComponent(location.hash.slice('#token='.length));
    sessionStorage.setItem(TOKEN_KEY, token);
    history.replaceState(null, '', location.pathname);
  }

  class ApiError extends Error {}

  // One call of the API; the station's error sentence on a refusal.
  async function api(path, options = {}) {
    const headers = Object.assign({ Authorization: 'Bearer ' + token }, options.headers || {});
    const res = await fetch(path, Object.assign({}, options, { headers }));
    if (res.status === 401) {
      signOut('The station refused the token.');
      throw new ApiError('the token was refused');
    }
    const type = res.headers.get('Content-Type') || '';
    if (!res.ok) {
      let why = res.status + ' ' + res.statusText;
      if (type.includes('json')) {
        const body = await res.json();
        if (body && typeof body.error === 'string') why = body.error;
      }
      throw new ApiError(why);
    }
    return type.includes('json') ? res.json() : res.blob();
  }

  function text(id, value) {
    $(id).textContent = value;
  }

  function duration(s) {
    if (!(s >= 0)) return 'not known';
    if (s < 90) return Math.round(s) + ' s';
    if (s < 5400) return Math.round(s / 60) + ' min';
    return (s / 3600).toFixed(1) + ' h';
  }

  function clock(t_s) {
    const h = Math.floor(t_s / 3600), m = Math.floor((t_s % 3600) / 60), s = Math.floor(t_s % 60);
    return h + ':' + String(m).padStart(2, '0') + ':' + String(s).padStart(2, '0');
  }

  // ---- the vehicle, the campaign, the data ----

  const COMMANDS_FOR = {
    waiting: ['start', 'end'],
    running: ['pause', 'end'],
    paused: ['resume', 'end'],
    ended: [],
  };

  function showStatus(st) {
    const badge = $('campaign');
    badge.dataset.state = st.campaign;
    badge.textContent = 'campaign: ' + st.campaign;
    const allowed = COMMANDS_FOR[st.campaign] || [];
    for (const b of document.querySelectorAll('#commands button')) {
      b.disabled = !allowed.includes(b.dataset.command);
    }
    text('d-captures', st.captures_complete + ' complete of ' + st.captures + ' announced');
    text('d-bytes', (st.capture_bytes / 1e6).toFixed(1) + ' MB');
    text('d-mission', st.mission ? st.mission.name + ' (version ' + st.mission.version + ')' : 'none uploaded');
    const v = st.vehicle;
    if (!v) return;
    text('v-state', v.state);
    text('v-soc', Math.round(100 * v.soc) + ' %');
    $('v-soc-meter').value = v.soc;
    text('v-voltage', v.voltage_v.toFixed(2) + ' V');
    text('v-flights', String(v.flights));
    text('v-next', v.next_flight_s === 0 ? 'due now' : v.next_flight_s > 0 ? 'in about ' + duration(v.next_flight_s) : 'not scheduled');
    text('v-health', v.health);
    text('v-mission', v.mission_name + (v.mission_version > 0 ? ' (version ' + v.mission_version + ')' : ' (as started)'));
    const age = (Date.now() - Date.parse(v.received_utc)) / 1000;
    text('v-seen', 'vehicle clock ' + clock(v.t_s) + ', ' + duration(Math.max(0, age)) +
      ' ago (it checks in while on the pad)');
  }

  // ---- charts ----

  let socChart = null, padChart = null;

  function makeCharts() {
    Chart.defaults.font.family = getComputedStyle(document.body).fontFamily;
    Chart.defaults.animation = false;
    socChart = new Chart($('soc-chart'), {
      type: 'line',
      data: { datasets: [{ label: 'state of charge [%]', data: [], borderColor: '#1f6feb', pointRadius: 1.5, spanGaps: false }] },
      options: {
        maintainAspectRatio: false,
        parsing: false,
        scales: {
          x: { type: 'linear', title: { display: true, text: 'vehicle time [h]' } },
          y: { min: 0, max: 100, title: { display: true, text: 'state of charge [%]' } },
        },
        plugins: { legend: { display: false } },
      },
    });
    padChart = new Chart($('pad-chart'), {
      type: 'scatter',
      data: {
        datasets: [
          { label: 'pad', data: [], showLine: true, borderColor: '#5a6475', pointRadius: 0, fill: false },
          { label: 'touchdowns', data: [], backgroundColor: 'rgba(31,111,235,0.7)', pointRadius: 4 },
        ],
      },
      options: {
        aspectRatio: 1,
        parsing: false,
        scales: {
          x: { type: 'linear', title: { display: true, text: 'pad x [m]' } },
          y: { type: 'linear', title: { display: true, text: 'pad y [m]' } },
        },
        plugins: { legend: { position: 'bottom' } },
      },
    });
  }

  function showBattery(checkins) {
    // One point per check-in; a gap where the vehicle flew (no check-ins).
    const points = [];
    let last = null;
    for (const c of checkins) {
      if (last !== null && c.t_s - last > 120) points.push({ x: (last + c.t_s) / 7200, y: null });
      points.push({ x: c.t_s / 3600, y: 100 * c.soc });
      last = c.t_s;
    }
    socChart.data.datasets[0].data = points;
    socChart.update();
  }

  function showTouchdowns(flights, padSize) {
    const h = padSize / 2;
    padChart.data.datasets[0].data = [
      { x: -h, y: -h }, { x: h, y: -h }, { x: h, y: h }, { x: -h, y: h }, { x: -h, y: -h },
    ];
    padChart.data.datasets[1].data = flights
      .filter((f) => f.outcome === 'pad' || f.outcome === 'off_pad')
      .map((f) => ({ x: f.x_m, y: f.y_m }));
    const r = 1.25 * h;
    for (const a of ['x', 'y']) {
      padChart.options.scales[a].min = -r;
      padChart.options.scales[a].max = r;
    }
    padChart.update();
  }

  // ---- tables ----

  function cell(row, value) {
    const td = document.createElement('td');
    td.textContent = value;
    row.appendChild(td);
  }

  function showFlights(flights) {
    const body = document.querySelector('#flights tbody');
    const rows = [];
    for (const f of flights.slice().reverse()) {
      const tr = document.createElement('tr');
      cell(tr, f.number);
      cell(tr, clock(f.takeoff_s));
      cell(tr, f.touchdown_s > 0 ? clock(f.touchdown_s) : '');
      cell(tr, f.outcome);
      cell(tr, f.x_m.toFixed(3));
      cell(tr, f.y_m.toFixed(3));
      cell(tr, f.mission_name + (f.mission_version > 0 ? ' v' + f.mission_version : ''));
      rows.push(tr);
    }
    body.replaceChildren(...rows);
  }

  function showEvents(events) {
    const items = events.slice().reverse().map((e) => {
      const li = document.createElement('li');
      li.textContent = (e.t_s > 0 ? clock(e.t_s) + ' ' : '') + e.source + ': ' + e.text;
      return li;
    });
    $('events').replaceChildren(...items);
  }

  // ---- the data catalogue, a flight at a time ----

  let shownFlight = null;
  let generation = 0;  // the latest showCatalogue call; older ones stop
  let thumbnailUrls = [];
  let completeCount = -1;
  let followLatest = true;  // until the operator picks a flight

  function updateFlightChoices(flights) {
    const select = $('catalogue-flight');
    const numbers = flights.map((f) => String(f.number));
    const have = Array.from(select.options).map((o) => o.value);
    if (numbers.join() === have.join()) return;
    const keep = select.value;
    select.replaceChildren(...numbers.map((n) => new Option('flight ' + n, n)));
    const latest = numbers[numbers.length - 1] || '';
    select.value = !followLatest && numbers.includes(keep) ? keep : latest;
    if (select.value !== shownFlight) catalogue(select.value);
  }

  function catalogue(flight) {
    showCatalogue(flight).catch((e) => message('catalogue: ' + e.message));
  }

  // Shows the flight's captures; called again for the same flight, adds
  // only the captures that arrived since.
  let shownNames = new Set();
  async function showCatalogue(flight) {
    const mine = ++generation;
    if (flight !== shownFlight) {
      shownFlight = flight;
      for (const u of thumbnailUrls) URL.revokeObjectURL(u);
      thumbnailUrls = [];
      shownNames = new Set();
      $('thumbnails').replaceChildren();
      text('catalogue-summary', '');
    }
    if (!flight) return;
    const list = await api('/api/v1/captures?flight=' + encodeURIComponent(flight));
    if (mine !== generation) return;
    const complete = list.captures.filter((c) => c.state === 'complete');
    const bytes = complete.reduce((n, c) => n + c.bytes, 0);
    text('catalogue-summary', complete.length + ' captures complete, ' + (bytes / 1e6).toFixed(1) + ' MB' +
      (complete.length > THUMBNAILS_PER_FLIGHT ? ' (the first ' + THUMBNAILS_PER_FLIGHT + ' shown)' : ''));
    for (const c of complete.slice(0, THUMBNAILS_PER_FLIGHT)) {
      if (shownNames.has(c.name)) continue;
      const blob = await api('/api/v1/captures/' + encodeURIComponent(c.name) + '/thumbnail');
      if (flight !== shownFlight) return;  // another flight chosen meanwhile
      if (shownNames.has(c.name)) continue;  // a later call showed it
      shownNames.add(c.name);
      const url = URL.createObjectURL(blob);
      thumbnailUrls.push(url);
      const fig = document.createElement('figure');
      const img = document.createElement('img');
      img.src = url;
      img.alt = 'thermal capture ' + c.name;
      const cap = document.createElement('figcaption');
      cap.textContent = c.name + ' · ' + c.meta.lat_deg.toFixed(6) + ', ' + c.meta.lon_deg.toFixed(6);
      fig.append(img, cap);
      $('thumbnails').appendChild(fig);
    }
  }

  // ---- the operator's actions ----

  async function command(name) {
    if (name === 'end' && !confirm('End the campaign? The vehicle finishes its flight, lands and stays charged on the pad.')) return;
    try {
      const r = await api('/api/v1/commands', {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ command: name }),
      });
      message('');
      text('campaign', 'campaign: ' + r.campaign);
      refresh();
    } catch (e) {
      message(name + ': ' + e.message);
    }
  }

  async function uploadMission(event) {
    event.preventDefault();
    const file = $('mission-file').files[0];
    if (!file) {
      text('mission-result', 'Choose a mission file first.');
      return;
    }
    try {
      const r = await api('/api/v1/mission?format=yaml', {
        method: 'POST',
        headers: { 'Content-Type': 'text/plain' },
        body: await file.text(),
      });
      text('mission-result', 'Mission ' + r.name + ' is version ' + r.version +
        ': the vehicle flies it from its next takeoff after it checks in.');
      refresh();
    } catch (e) {
      text('mission-result', 'Refused: ' + e.message);
    }
  }

  function message(m) {
    text('message', m);
  }

  // ---- polling ----

  let timer = null;

  async function refresh() {
    try {
      const [status, checkins, flights, events] = await Promise.all([
        api('/api/v1/status'),
        api('/api/v1/checkins?last=5000'),
        api('/api/v1/flights'),
        api('/api/v1/events?last=100'),
      ]);
      showStatus(status);
      showBattery(checkins.checkins);
      showTouchdowns(flights.flights, status.pad_size_m);
      showFlights(flights.flights);
      showEvents(events.events);
      updateFlightChoices(flights.flights);
      // New data at the station: the flight shown may have more captures.
      if (status.captures_complete !== completeCount) {
        completeCount = status.captures_complete;
        if (shownFlight) catalogue(shownFlight);
      }
      message('');
    } catch (e) {
      if (e instanceof ApiError) message('station: ' + e.message);
      else message('the station does not answer (' + e.message + ')');
    }
  }

  function signOut(why) {
    sessionStorage.removeItem(TOKEN_KEY);
    token = null;
    clearInterval(timer);
    $('console').hidden = true;
    $('login').hidden = false;
    message(why);
    $('login').querySelector('p').textContent = why + ' Paste the operator token again.';
  }

  function signIn() {
    $('login').hidden = true;
    $('console').hidden = false;
    if (!socChart) makeCharts();
    refresh();
    clearInterval(timer);
    timer = setInterval(refresh, POLL_MS);
  }

  document.addEventListener('DOMContentLoaded', () => {
    for (const b of document.querySelectorAll('#commands button')) {
      b.addEventListener('click', () => command(b.dataset.command));
    }
    $('mission-form').addEventListener('submit', uploadMission);
    $('catalogue-flight').addEventListener('change', (e) => {
      const numbers = Array.from(e.target.options).map((o) => o.value);
      followLatest = e.target.value === numbers[numbers.length - 1];
      catalogue(e.target.value);
    });
    $('login-form').addEventListener('submit', (e) => {
      e.preventDefault();
      token = $('token').value.trim();
      sessionStorage.setItem(TOKEN_KEY, token);
      signIn();
    });
    if (token) signIn();
    else $('login').hidden = false;
  });
})();
