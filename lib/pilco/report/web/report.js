// pilco report: draws the embedded run data (report_data.hpp's JSON) with Vega-Lite, and
// animates each trial on a canvas. No network: everything the page needs is in the page.
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('pilco-data').textContent);
  const sc = data.scenario;
  const root = document.getElementById('report');
  const pending = [];  // the charts' vegaEmbed promises

  // ---------------------------------------------------------------- helpers

  function el(tag, attributes, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) {
      if (k === 'class') node.className = v;
      else if (k === 'text') node.textContent = v;
      else node.setAttribute(k, v);
    }
    for (const c of children) node.append(c);
    return node;
  }

  // A table {columns, rows} as objects, one per row.
  function records(table) {
    return table.rows.map((row) => Object.fromEntries(table.columns.map((c, i) => [c, row[i]])));
  }

  function has(table, column) { return table.columns.includes(column); }

  function fmt(x, digits = 4) {
    if (x === null || x === undefined || Number.isNaN(x)) return '–';
    return Number(x).toPrecision(digits).replace(/\.?0+(e|$)/, '$1');
  }

  function csvText(rows) {
    if (rows.length === 0) return '';
    const columns = Object.keys(rows[0]);
    const quote = (v) => {
      if (v === null || v === undefined) return '';
      const s = String(v);
      return /[",\n]/.test(s) ? '"' + s.replace(/"/g, '""') + '"' : s;
    };
    return [columns.join(','), ...rows.map((r) => columns.map((c) => quote(r[c])).join(','))].join('\n') + '\n';
  }

  function download(name, text, type) {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  const fileStem = (data.folder || (sc && sc.name) || 'pilco-summary').replace(/[^A-Za-z0-9_.-]+/g, '_');

  // A card with a title, a caption, a chart and a CSV button for the chart's data.
  function chartCard(container, id, title, caption, spec, rows, wide) {
    const figure = el('div', { class: 'figure', id: 'figure-' + id });
    const csv = el('button', { type: 'button', class: 'csv', title: 'Download the data of this figure as CSV', text: 'CSV' });
    csv.addEventListener('click', () => download(fileStem + '-' + id + '.csv', csvText(rows), 'text/csv'));
    const card = el('section', { class: 'card chart' + (wide ? ' wide' : ''), 'data-chart': id },
      el('header', {}, el('h3', { text: title }), csv), el('p', { class: 'caption', text: caption }), figure);
    container.append(card);
    if (rows.length === 0) {
      figure.append(el('p', { class: 'empty', text: 'nothing to draw yet' }));
      card.dataset.empty = '1';
      return Promise.resolve();
    }
    const full = Object.assign({
      $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
      width: 'container',
      height: 240,
      config: { view: { stroke: null }, axis: { grid: true, gridOpacity: 0.35 }, font: 'DejaVu Sans, sans-serif' },
    }, spec);
    const done = vegaEmbed(figure, full, {
      renderer: 'svg',
      actions: { export: true, source: false, compiled: false, editor: false },
      downloadFileName: fileStem + '-' + id,
    }).then((result) => { card.dataset.drawn = '1'; return result; });
    pending.push(done);
    return done;
  }

  // ------------------------------------------------- summary of many runs

  // `pilco summary --report`: per configuration, its success and the median and quartiles of
  // the real cost per trial over its runs.
  if (data.kind === 'summary') {
    document.title = 'pilco summary';
    root.replaceChildren(el('h1', { text: 'pilco summary' }),
      el('p', { class: 'subtitle', text: data.configurations.length + ' configurations, ' +
        data.configurations.reduce((n, c) => n + c.runs, 0) + ' runs' }));
    const pct = (x) => (x === null ? '–' : Math.round(100 * x) + '%');
    const table = el('table', { class: 'summary' });
    table.append(el('tr', {}, ...['configuration', 'runs', 'solved / counted', 'success [95% CI]', 'first solved trial (median)']
      .map((h) => el('th', { text: h }))));
    for (const c of data.configurations)
      table.append(el('tr', {}, el('td', { text: c.name }), el('td', { text: String(c.runs) }),
        el('td', { text: c.solved + ' / ' + c.counted }),
        el('td', { text: pct(c.success_rate) + ' [' + pct(c.success_low) + ', ' + pct(c.success_high) + ']' }),
        el('td', { text: c.first_solved_median === null ? '–' : String(c.first_solved_median) })));
    root.append(el('section', { class: 'card wide' }, el('h3', { text: 'Configurations' }), table));
    const grid = el('div', { class: 'grid' });
    root.append(el('h2', { text: 'Learning' }), grid);
    const curves = [];
    for (const c of data.configurations)
      for (const r of records(c.curve)) curves.push(Object.assign({ configuration: c.name }, r));
    chartCard(grid, 'summary-curves', 'Learning curves',
      'Real cost per trial: the median over the runs of each configuration (line) and its quartiles (band).',
      {
        data: { values: curves },
        layer: [
          { mark: { type: 'area', opacity: 0.2 },
            encoding: { x: { field: 'trial', type: 'quantitative', title: 'trial', axis: { tickMinStep: 1, format: 'd' } },
              y: { field: 'q1', type: 'quantitative', title: 'real cost' }, y2: { field: 'q3' },
              color: { field: 'configuration', type: 'nominal' } } },
          { mark: { type: 'line', point: true },
            encoding: { x: { field: 'trial', type: 'quantitative' }, y: { field: 'median', type: 'quantitative' },
              color: { field: 'configuration', type: 'nominal' },
              tooltip: [{ field: 'configuration' }, { field: 'trial' }, { field: 'runs' },
                { field: 'median', format: '.4g' }, { field: 'q1', format: '.4g' }, { field: 'q3', format: '.4g' }] } },
        ],
      }, curves, true);
    const rates = data.configurations.map((c) => ({ configuration: c.name, success: c.success_rate,
      low: c.success_low, high: c.success_high, runs: c.counted }));
    chartCard(grid, 'summary-success', 'Success rate',
      'Solved runs per configuration with the 95% Wilson interval.',
      {
        data: { values: rates },
        height: 36 * rates.length + 20,
        layer: [
          { mark: { type: 'rule' }, encoding: { y: { field: 'configuration', type: 'nominal', title: null },
            x: { field: 'low', type: 'quantitative', title: 'success rate', scale: { domain: [0, 1] }, axis: { format: '%' } },
            x2: { field: 'high' } } },
          { mark: { type: 'point', filled: true, size: 80 },
            encoding: { y: { field: 'configuration', type: 'nominal' }, x: { field: 'success', type: 'quantitative' },
              tooltip: [{ field: 'configuration' }, { field: 'success', format: '.0%' }, { field: 'low', format: '.0%' },
                { field: 'high', format: '.0%' }, { field: 'runs' }] } },
        ],
      }, rates, true);
    window.pilcoReport = { data };
    whenDrawn();
    return;
  }

  // ------------------------------------------------------------ derived data

  const dt = sc.dt;
  const trialsTable = data.trials ? records(data.trials) : [];
  const trajectories = new Map(data.trajectories.map((t) => [t.trial, t.table]));
  const predictionOfTrial = new Map();
  for (const p of data.predictions) if (p.trial !== null) predictionOfTrial.set(p.trial, p);
  const optimisationOf = new Map(data.optimisation.map((o) => [o.iteration, o.table]));

  // Experience (interaction time) after each trial: the steps it ran times dt, summed.
  const experienceAfter = new Map();
  {
    let total = 0;
    for (const r of trialsTable) {
      total += (r.steps || 0) * dt;
      experienceAfter.set(r.trial, total);
    }
  }
  const trialRecord = new Map(trialsTable.map((r) => [r.trial, r]));

  // ------------------------------------------------------------------ header

  const titleText = 'pilco report: ' + sc.name;
  document.title = titleText;
  root.replaceChildren();
  root.append(el('h1', { text: titleText }));
  root.append(el('p', { class: 'subtitle', text:
    (data.kind === 'run' ? 'run folder ' : 'pilco evaluate output ') + data.folder + ' · plant ' + sc.plant_type +
    ' · dt ' + fmt(dt) + ' s · horizon ' + sc.horizon + ' steps' }));
  {
    const facts = el('ul', { class: 'facts' });
    if (data.kind === 'run') {
      const solved = trialsTable.filter((r) => r.solved === 1);
      const policyTrials = trialsTable.filter((r) => r.iteration > 0);
      facts.append(el('li', {}, el('b', { text: 'trials ' }), String(trialsTable.length)));
      facts.append(el('li', {}, el('b', { text: 'iterations ' }),
        String(policyTrials.length) + ' of ' + sc.iterations));
      facts.append(el('li', {}, el('b', { text: 'first solved ' }),
        solved.length ? 'trial ' + solved[0].trial + ' (after ' + fmt(experienceAfter.get(solved[0].trial)) + ' s of experience)' : 'none yet'));
      if (trialsTable.length)
        facts.append(el('li', {}, el('b', { text: 'experience ' }), fmt(experienceAfter.get(trialsTable[trialsTable.length - 1].trial)) + ' s'));
    } else {
      facts.append(el('li', {}, el('b', { text: 'rollouts ' }), String(data.trajectories.length)));
    }
    root.append(facts);
  }
  for (const note of data.notes) root.append(el('p', { class: 'note', text: note }));

  // ---------------------------------------------------------- whole-run charts

  if (data.kind === 'run') {
    root.append(el('h2', { text: 'Learning' }));
    const grid = el('div', { class: 'grid' });
    root.append(grid);

    const curve = [];
    for (const r of trialsTable) {
      const x = experienceAfter.get(r.trial);
      const solved = r.solved === 1 ? 'solved' : 'not solved';
      if (r.real_cost !== null) curve.push({ trial: r.trial, experience: x, series: 'real cost', cost: r.real_cost, solved });
      if (r.predicted_cost !== null) curve.push({ trial: r.trial, experience: x, series: 'predicted J', cost: r.predicted_cost, solved });
    }
    chartCard(grid, 'learning-curve', 'Learning curve',
      'Predicted expected cost J of each policy and the real cost of its trial, against the interaction time so far; solved trials are marked ◆.',
      {
        data: { values: curve },
        layer: [
          { mark: { type: 'line', point: true },
            encoding: {
              x: { field: 'experience', type: 'quantitative', title: 'interaction time [s]' },
              y: { field: 'cost', type: 'quantitative', title: 'cumulative cost' },
              color: { field: 'series', type: 'nominal', title: null },
              tooltip: [{ field: 'trial' }, { field: 'series' }, { field: 'cost', format: '.4g' }, { field: 'solved' }],
            } },
          { transform: [{ filter: "datum.solved === 'solved' && datum.series === 'real cost'" }],
            mark: { type: 'point', shape: 'diamond', size: 140, filled: true, color: '#1a7f37' },
            encoding: { x: { field: 'experience', type: 'quantitative' }, y: { field: 'cost', type: 'quantitative' } } },
        ],
      }, curve);

    const errors = [];
    for (const m of data.model_errors) {
      m.variables.forEach((v, a) => errors.push({
        iteration: m.iteration, trial: m.trial, variable: v, rmse: m.rmse[a], target_std: m.target_std[a],
        relative_rmse: m.target_std[a] > 0 ? m.rmse[a] / m.target_std[a] : null, mean_z: m.mean_z[a],
      }));
    }
    chartCard(grid, 'model-errors', "Model's one-step errors",
      "Each iteration's dynamics model predicting the next state along the trial it was not trained on (its own policy's): RMSE relative to the spread of the targets.",
      {
        data: { values: errors },
        mark: { type: 'line', point: true },
        encoding: {
          x: { field: 'iteration', type: 'quantitative', title: 'iteration', axis: { tickMinStep: 1 } },
          y: { field: 'relative_rmse', type: 'quantitative', title: 'RMSE / target std' },
          color: { field: 'variable', type: 'nominal' },
          tooltip: [{ field: 'iteration' }, { field: 'variable' }, { field: 'rmse', format: '.3g' },
            { field: 'relative_rmse', format: '.3g' }, { field: 'mean_z', title: 'mean |z|', format: '.3g' }],
        },
      }, errors);
  }

  // ----------------------------------------------------------- per-trial view

  const trials = data.trajectories.map((t) => t.trial);
  const perTrial = el('div', { class: 'grid' });
  const picker = el('select', { id: 'trial-picker' });
  for (const k of trials) {
    const r = trialRecord.get(k);
    const what = data.kind === 'evaluate' ? 'rollout ' + k
      : 'trial ' + k + (r && r.iteration > 0 ? ' (policy of iteration ' + r.iteration + ')' : ' (random actions)') +
        (r && r.solved === 1 ? ' · solved' : '');
    picker.append(el('option', { value: String(k), text: what }));
  }
  root.append(el('h2', { text: data.kind === 'run' ? 'Trials' : 'Rollouts' }));
  root.append(el('div', { class: 'trial-picker' }, el('label', { for: 'trial-picker', text: 'Show ' }), picker));
  root.append(perTrial);

  let animation = null;

  function showTrial(k) {
    const table = trajectories.get(k);
    const rows = table ? records(table) : [];
    const prediction = data.kind === 'evaluate' ? data.predictions[0] : predictionOfTrial.get(k);
    const predicted = prediction ? records(prediction.table) : [];
    const record = trialRecord.get(k);
    perTrial.replaceChildren();
    if (animation) animation.stop();

    // The optimiser's progress for the policy of this trial (the seed's figure 4.5).
    if (data.kind === 'run') {
      const opt = record && record.iteration > 0 ? optimisationOf.get(record.iteration) : undefined;
      const progress = opt ? records(opt).map((r) => Object.assign({}, r, {
        search: 'search ' + r.search + (r.kept === 1 ? ' (kept)' : '') })) : [];
      chartCard(perTrial, 'optimisation', 'Policy optimisation' + (record && record.iteration > 0 ? ', iteration ' + record.iteration : ''),
        'Expected cost J of the best policy so far against the optimiser iteration, for each search of the iteration.',
        {
          data: { values: progress },
          mark: { type: 'line', interpolate: 'step-after' },
          encoding: {
            x: { field: 'iteration', type: 'quantitative', title: 'optimiser iteration' },
            y: { field: 'best_J', type: 'quantitative', title: 'best J so far', scale: { zero: false } },
            color: { field: 'search', type: 'nominal', title: null },
            tooltip: [{ field: 'search' }, { field: 'iteration' }, { field: 'evaluations' },
              { field: 'best_J', format: '.6g' }, { field: 'seconds', format: '.1f' }],
          },
        }, progress);
    }

    // Immediate cost, predicted (mean ± 2 std) against real (the seed's figure 4.6).
    const costRows = [];
    for (const p of predicted)
      costRows.push({ time: p.time, series: 'predicted', cost: p.cost_mean,
        low: p.cost_mean - 2 * p.cost_std, high: p.cost_mean + 2 * p.cost_std });
    if (rows.length && has(table, 'cost'))
      for (const r of rows) costRows.push({ time: r.time, series: 'real', cost: r.cost, low: null, high: null });
    chartCard(perTrial, 'cost', 'Immediate cost',
      'Predicted immediate cost (mean ± 2 std, shaded) against the cost the trial incurred.',
      {
        data: { values: costRows },
        layer: [
          { transform: [{ filter: "datum.series === 'predicted'" }],
            mark: { type: 'area', opacity: 0.25, color: '#4c78a8' },
            encoding: { x: { field: 'time', type: 'quantitative', title: 'time [s]' },
              y: { field: 'low', type: 'quantitative', title: 'immediate cost' }, y2: { field: 'high' } } },
          { mark: { type: 'line', point: { size: 18 } },
            encoding: { x: { field: 'time', type: 'quantitative' }, y: { field: 'cost', type: 'quantitative' },
              color: { field: 'series', type: 'nominal', title: null, scale: { domain: ['predicted', 'real'], range: ['#4c78a8', '#e45756'] } },
              tooltip: [{ field: 'series' }, { field: 'time', format: '.2f' }, { field: 'cost', format: '.4g' }] } },
        ],
      }, costRows);

    // Predicted marginal of every state variable (95% band) against the real trajectory.
    const stateRows = [];
    for (const v of sc.state) {
      for (const p of predicted) {
        const s = Math.sqrt(Math.max(0, p['cov.' + v + '.' + v]));
        stateRows.push({ variable: v, time: p.time, series: 'predicted', value: p['mean.' + v],
          low: p['mean.' + v] - 1.96 * s, high: p['mean.' + v] + 1.96 * s });
      }
      if (table && has(table, v))
        for (const r of rows) stateRows.push({ variable: v, time: r.time, series: 'real', value: r[v], low: null, high: null });
    }
    chartCard(perTrial, 'states', 'State distribution',
      'Predicted marginal of each state variable (mean and 95% band) against the measured trajectory.',
      {
        data: { values: stateRows },
        facet: { field: 'variable', type: 'nominal', title: null, sort: sc.state },
        columns: Math.min(3, sc.state.length),
        resolve: { scale: { y: 'independent' } },
        spec: {
          width: 300, height: 150,
          layer: [
            { transform: [{ filter: "datum.series === 'predicted'" }],
              mark: { type: 'area', opacity: 0.25, color: '#4c78a8' },
              encoding: { x: { field: 'time', type: 'quantitative', title: 'time [s]', axis: { tickCount: 6 } },
                y: { field: 'low', type: 'quantitative', title: null }, y2: { field: 'high' } } },
            { mark: { type: 'line' },
              encoding: { x: { field: 'time', type: 'quantitative' }, y: { field: 'value', type: 'quantitative' },
                color: { field: 'series', type: 'nominal', title: null, scale: { domain: ['predicted', 'real'], range: ['#4c78a8', '#e45756'] } } } },
          ],
        },
        width: undefined, height: undefined,
      }, stateRows, true);

    // The animation of the trial.
    const card = el('section', { class: 'card wide', 'data-chart': 'animation' },
      el('header', {}, el('h3', { text: 'Animation' })),
      el('p', { class: 'caption', text: 'The trial as it ran' +
        (predicted.length && geometries[sc.plant_type] ? ', with the 95% ellipse of the predicted tip position' : '') +
        (!geometries[sc.plant_type] && sc.plant_type !== 'unicycle' ? ' (one bar per state variable, scaled by its largest value in the trial)' : '') +
        '; the bar below is the control (of its limit), the bar at the right the immediate cost.' }));
    perTrial.append(card);
    if (rows.length) animation = new TrialAnimation(card, k, table, rows, predicted, record);
    else card.append(el('p', { class: 'empty', text: 'no trajectory' }));
  }

  // ----------------------------------------------------------- plant drawings

  const params = (sc.plant && sc.plant.parameters) || {};
  const param = (name, fallback) => (typeof params[name] === 'number' ? params[name] : fallback);

  // Per plant: the points to draw (a chain of joints) for a state; angles as in the plant's
  // equations. Anything else (a linear system) is drawn as bars.
  const geometries = {
    pendulum: (s) => {
      const l = param('length', 1);
      return { ground: false, chain: [[0, 0], [l * Math.sin(s.theta), -l * Math.cos(s.theta)]] };
    },
    cart_pole: (s) => {
      const l = param('pole_length', 0.5);
      return { cart: s.x, chain: [[s.x, 0], [s.x + l * Math.sin(s.theta), -l * Math.cos(s.theta)]] };
    },
    double_pendulum: (s) => twoLinks(0, s),
    pendubot: (s) => twoLinks(0, s),
    cart_double_pendulum: (s) => Object.assign(twoLinks(s.x, s), { cart: s.x }),
  };
  function twoLinks(x0, s) {
    const l1 = param('link1_length', 0.5), l2 = param('link2_length', 0.5);
    const j1 = [x0 - l1 * Math.sin(s.theta1), l1 * Math.cos(s.theta1)];
    return { chain: [[x0, 0], j1, [j1[0] - l2 * Math.sin(s.theta2), j1[1] + l2 * Math.cos(s.theta2)]] };
  }

  // The state at row r: the latent (noise-free) value where the trial has it, else the measured.
  function stateAt(table, row) {
    const s = {};
    table.columns.forEach((c, i) => {
      if (c.startsWith('latent.')) s[c.slice(7)] = row[i];
      else if (!(c in s)) s[c] = row[i];
    });
    return s;
  }

  // The 2 x 2 covariance of the tip under the predicted state distribution, linearised.
  function tipCovariance(geometry, p) {
    const vars = sc.state;
    const mean = {};
    for (const v of vars) mean[v] = p['mean.' + v];
    const tip = (s) => { const c = geometry(s).chain; return c[c.length - 1]; };
    const t0 = tip(mean);
    const J = vars.map((v) => {
      const h = 1e-6 * Math.max(1, Math.abs(mean[v]));
      const s = Object.assign({}, mean, { [v]: mean[v] + h });
      const t1 = tip(s);
      return [(t1[0] - t0[0]) / h, (t1[1] - t0[1]) / h];
    });
    const cov = (a, b) => p['cov.' + (vars.indexOf(a) <= vars.indexOf(b) ? a + '.' + b : b + '.' + a)];
    const S = [[0, 0], [0, 0]];
    vars.forEach((a, i) => vars.forEach((b, j) => {
      const c = cov(a, b);
      for (let u = 0; u < 2; ++u) for (let w = 0; w < 2; ++w) S[u][w] += J[i][u] * c * J[j][w];
    }));
    return { centre: t0, S };
  }

  class TrialAnimation {
    constructor(card, trial, table, rows, predicted, record) {
      this.trial = trial;
      this.table = table;
      this.rows = rows;
      this.predicted = predicted;
      this.record = record;
      this.geometry = geometries[sc.plant_type];
      this.canvas = el('canvas', { class: 'animation', width: '880', height: '400' });
      this.play = el('button', { type: 'button', class: 'play', text: '▶ Play' });
      this.scrub = el('input', { type: 'range', class: 'scrubber', min: '0', max: String(rows.length - 1), value: '0', step: '1',
        'aria-label': 'time step' });
      this.clock = el('output', { class: 'clock' });
      card.append(this.canvas, el('div', { class: 'player' }, this.play, this.scrub, this.clock));
      this.play.addEventListener('click', () => (this.timer ? this.stop() : this.start()));
      this.scrub.addEventListener('input', () => this.draw(Number(this.scrub.value)));
      this.bounds = this.computeBounds();
      this.draw(0);
    }

    start() {
      if (Number(this.scrub.value) >= this.rows.length - 1) this.scrub.value = '0';
      this.play.textContent = '❚❚ Pause';
      let last = performance.now();
      let carried = 0;
      const tick = (now) => {
        carried += (now - last) / 1000;
        last = now;
        let step = Number(this.scrub.value);
        while (carried >= dt && step < this.rows.length - 1) { carried -= dt; ++step; }
        this.scrub.value = String(step);
        this.draw(step);
        if (step >= this.rows.length - 1) { this.stop(); return; }
        this.timer = requestAnimationFrame(tick);
      };
      this.timer = requestAnimationFrame(tick);
    }

    stop() {
      if (this.timer) cancelAnimationFrame(this.timer);
      this.timer = null;
      this.play.textContent = '▶ Play';
    }

    // The view: the whole trial when it fits at a size where the links are easy to see, else
    // a window that follows the cart (the track's ticks show its motion).
    computeBounds() {
      if (!this.geometry) return null;
      let x0 = Infinity, x1 = -Infinity, reach = 0.3;
      for (const row of this.table.rows) {
        const chain = this.geometry(stateAt(this.table, row)).chain;
        const [bx, by] = chain[0];
        for (const [x, y] of chain) {
          x0 = Math.min(x0, x); x1 = Math.max(x1, x);
          reach = Math.max(reach, Math.hypot(x - bx, y - by));
        }
      }
      const minimum = 1.9 * reach * 1.15;  // the links up or down fit the height
      const whole = (x1 - x0) / 2 + 0.2 * reach;
      const follow = whole > 4 * reach;
      return { cx: (x0 + x1) / 2, cy: 0, half: follow ? 4 * reach : Math.max(minimum, whole), follow };
    }

    draw(step) {
      const g = this.canvas.getContext('2d');
      const W = this.canvas.width, H = this.canvas.height;
      g.clearRect(0, 0, W, H);
      const row = this.table.rows[step];
      const s = stateAt(this.table, row);
      const plotW = W - 90;
      if (this.geometry) this.drawPlant(g, s, step, plotW, H - 60);
      else if (sc.plant_type === 'unicycle') this.drawUnicycle(g, step, plotW, H - 60);
      else this.drawBars(g, s, plotW, H - 60);
      this.drawControlBar(g, s, plotW, H);
      this.drawCostBar(g, s, W, H);
      g.fillStyle = '#1f2328';
      g.font = '14px DejaVu Sans, sans-serif';
      const experience = experienceAfter.get(this.trial);
      g.fillText((data.kind === 'run' ? 'trial ' : 'rollout ') + this.trial + '   t = ' + fmt(s.time, 3) + ' s', 12, 20);
      if (experience !== undefined) g.fillText('total experience ' + fmt(experience, 4) + ' s', 12, 40);
      this.clock.value = 'step ' + step + ' / ' + (this.rows.length - 1);
    }

    drawPlant(g, s, step, W, H) {
      const b = this.bounds;
      const shape = this.geometry(s);
      const scale = Math.min(W, H * 1.9) / (2 * b.half);
      const cx = b.follow ? shape.chain[0][0] : b.cx;
      const X = (x) => W / 2 + (x - cx) * scale;
      const Y = (y) => 30 + H / 2 - (y - b.cy) * scale;
      g.strokeStyle = '#8c959f';
      g.lineWidth = 1;
      if (shape.cart !== undefined) {
        g.beginPath(); g.moveTo(0, Y(0) + 14); g.lineTo(W, Y(0) + 14); g.stroke();
        // Ticks every 0.5 m along the track, labelled every metre.
        g.fillStyle = '#8c959f';
        g.font = '11px DejaVu Sans, sans-serif';
        for (let m = Math.ceil((cx - W / 2 / scale) * 2) / 2; m <= cx + W / 2 / scale; m += 0.5) {
          g.beginPath(); g.moveTo(X(m), Y(0) + 14); g.lineTo(X(m), Y(0) + 20); g.stroke();
          if (Math.abs(m - Math.round(m)) < 1e-9) g.fillText(String(Math.round(m)) + ' m', X(m) - 8, Y(0) + 32);
        }
        g.fillStyle = '#0969da';
        g.fillRect(X(shape.cart) - 28, Y(0) - 12, 56, 24);
      }
      if (this.predicted.length > step) {
        const { centre, S } = tipCovariance(this.geometry, this.predicted[step]);
        g.save();
        g.beginPath(); g.rect(0, 0, W, H + 30); g.clip();  // a wide ellipse stays in the picture
        drawEllipse(g, X, Y, centre, S, scale, W);
        g.restore();
      }
      g.strokeStyle = '#cf222e';
      g.lineWidth = 6;
      g.lineCap = 'round';
      g.beginPath();
      shape.chain.forEach(([x, y], i) => (i ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y))));
      g.stroke();
      g.fillStyle = '#1f2328';
      for (const [x, y] of shape.chain) { g.beginPath(); g.arc(X(x), Y(y), 4, 0, 2 * Math.PI); g.fill(); }
    }

    // The unicycle from above (its path, heading) and from the front and side (roll, pitch).
    drawUnicycle(g, step, W, H) {
      const get = (r, name) => { const s = stateAt(this.table, r); return s[name] || 0; };
      const pts = this.table.rows.map((r) => [get(r, 'xc'), get(r, 'yc')]);
      const half = Math.max(0.5, ...pts.map(([x, y]) => Math.max(Math.abs(x), Math.abs(y)))) * 1.2;
      const size = Math.min(W / 2, H) - 20;
      const X = (x) => 20 + size / 2 + (x / half) * size / 2;
      const Y = (y) => 50 + size / 2 - (y / half) * size / 2;
      g.strokeStyle = '#d1d9e0'; g.strokeRect(20, 50, size, size);
      g.fillStyle = '#59636e'; g.font = '12px DejaVu Sans, sans-serif';
      g.fillText('from above (xc, yc)', 24, 64);
      g.strokeStyle = '#8c959f'; g.lineWidth = 1; g.beginPath();
      pts.slice(0, step + 1).forEach(([x, y], i) => (i ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y))));
      g.stroke();
      const s = stateAt(this.table, this.table.rows[step]);
      const [x, y] = pts[step];
      const yaw = s.phi || 0;
      g.strokeStyle = '#cf222e'; g.lineWidth = 3; g.beginPath();
      g.moveTo(X(x), Y(y)); g.lineTo(X(x) + 18 * Math.cos(yaw), Y(y) - 18 * Math.sin(yaw)); g.stroke();
      const views = [['front: roll θ', s.theta || 0], ['side: pitch ψf', s.psif || 0]];
      views.forEach(([label, angle], i) => {
        const ox = 40 + size + i * (W - size - 40) / 2 + (W - size - 40) / 4, oy = 50 + size - 40;
        const r = 22, l = size * 0.5;
        g.fillStyle = '#59636e'; g.fillText(label, ox - 40, 64);
        g.strokeStyle = '#8c959f'; g.lineWidth = 1; g.beginPath(); g.moveTo(ox - 60, oy + r); g.lineTo(ox + 60, oy + r); g.stroke();
        g.strokeStyle = '#0969da'; g.lineWidth = 3; g.beginPath(); g.arc(ox, oy, r, 0, 2 * Math.PI); g.stroke();
        g.strokeStyle = '#cf222e'; g.lineWidth = 6; g.lineCap = 'round'; g.beginPath();
        g.moveTo(ox, oy); g.lineTo(ox + l * Math.sin(angle), oy - l * Math.cos(angle)); g.stroke();
      });
    }

    // Any other system: one bar per state variable, scaled by its largest value in the trial.
    drawBars(g, s, W, H) {
      const vars = sc.state;
      const width = (W - 40) / vars.length;
      vars.forEach((v, i) => {
        const column = this.table.columns.indexOf(v);
        const top = Math.max(1e-12, ...this.table.rows.map((r) => Math.abs(r[column])));
        const h = (s[v] / top) * (H / 2 - 40);
        const x = 20 + i * width;
        g.fillStyle = '#4c78a8';
        g.fillRect(x + width * 0.2, 30 + H / 2 - Math.max(h, 0), width * 0.6, Math.abs(h));
        g.fillStyle = '#1f2328';
        g.font = '12px DejaVu Sans, sans-serif';
        g.fillText(v, x + width * 0.2, H + 20);
      });
      g.strokeStyle = '#8c959f';
      g.beginPath(); g.moveTo(10, 30 + H / 2); g.lineTo(W - 10, 30 + H / 2); g.stroke();
    }

    drawControlBar(g, s, W, H) {
      const u = sc.controls.length ? s[sc.controls[0]] : undefined;
      if (u === undefined) return;
      const limit = sc.max_control.length ? sc.max_control[0] : Math.max(1e-12, ...this.table.rows.map((r) => Math.abs(r[this.table.columns.indexOf(sc.controls[0])])));
      const f = Math.max(-1, Math.min(1, u / limit));
      const left = 170, y = H - 22, half = (W - 20 - left) / 2, mid = left + half;
      g.strokeStyle = '#8c959f'; g.lineWidth = 1; g.strokeRect(mid - half, y, 2 * half, 12);
      g.fillStyle = '#1a7f37';
      g.fillRect(f >= 0 ? mid : mid + f * half, y, Math.abs(f) * half, 12);
      g.fillStyle = '#1f2328'; g.font = '12px DejaVu Sans, sans-serif';
      g.fillText(sc.controls[0] + ' = ' + fmt(u, 3) + (sc.controls.length > 1 ? ' (first of ' + sc.controls.length + ')' : ''), 12, y + 10);
    }

    drawCostBar(g, s, W, H) {
      if (s.cost === undefined) return;
      const x = W - 50, top = 40, height = H - 100;
      const c = Math.max(0, Math.min(1, s.cost));
      g.strokeStyle = '#8c959f'; g.lineWidth = 1; g.strokeRect(x, top, 16, height);
      g.fillStyle = '#e45756';
      g.fillRect(x, top + height * (1 - c), 16, height * c);
      g.fillStyle = '#1f2328'; g.font = '12px DejaVu Sans, sans-serif';
      g.fillText('cost', x - 6, top - 8);
      g.fillText(fmt(s.cost, 2), x - 6, top + height + 16);
    }
  }

  function drawEllipse(g, X, Y, centre, S, scale, width) {
    // 95% of a 2-D Gaussian lies within chi2(2) = 5.991 squared Mahalanobis distance.
    const a = S[0][0], b = S[0][1], d = S[1][1];
    const tr = (a + d) / 2, det = Math.sqrt(Math.max(0, ((a - d) / 2) ** 2 + b * b));
    const l1 = Math.max(0, tr + det), l2 = Math.max(0, tr - det);
    const angle = Math.abs(b) > 1e-15 ? Math.atan2(l1 - a, b) : (a >= d ? 0 : Math.PI / 2);
    const k = Math.sqrt(5.991);
    g.save();
    g.translate(X(centre[0]), Y(centre[1]));
    g.rotate(-angle);
    g.beginPath();
    g.ellipse(0, 0, Math.max(1, k * Math.sqrt(l1) * scale), Math.max(1, k * Math.sqrt(l2) * scale), 0, 0, 2 * Math.PI);
    g.fillStyle = 'rgba(76, 120, 168, 0.18)';
    g.strokeStyle = '#4c78a8';
    g.lineWidth = 1.5;
    // An ellipse wider than the picture (a prediction that has lost the system) is only outlined.
    if (k * Math.sqrt(l1) * scale < width / 2) g.fill();
    g.stroke();
    g.restore();
  }

  picker.addEventListener('change', () => { showTrial(Number(picker.value)); whenDrawn(); });

  // The page is ready (for people and for the browser test) once every chart has drawn.
  function whenDrawn() {
    document.body.dataset.ready = '0';
    const batch = pending.splice(0);
    Promise.all(batch).then(() => { document.body.dataset.ready = '1'; }, (error) => {
      console.error(error);
      root.append(el('p', { class: 'error', text: 'A chart could not be drawn: ' + error }));
      document.body.dataset.ready = 'error';
    });
  }

  if (trials.length) {
    // Start with the last trial that ran a learned policy, else the last trial.
    const learned = trials.filter((k) => (trialRecord.get(k) || {}).iteration > 0);
    const first = data.kind === 'evaluate' ? trials[0] : (learned.length ? learned[learned.length - 1] : trials[trials.length - 1]);
    picker.value = String(first);
    showTrial(first);
  } else {
    perTrial.append(el('p', { class: 'empty', text: 'no trial has finished yet' }));
  }
  window.pilcoReport = { data, showTrial, get animation() { return animation; } };
  whenDrawn();
})();
