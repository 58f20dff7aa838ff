// The script of caper's report.html: the 3D replay (three.js) and the plots (uPlot) of one run.
// Bundled with esbuild at build time and inlined into the page, so nothing is fetched when it opens.
// It reads the run from <script id="caper-data" type="application/json"> (written by report/ in
// C++: collision-shape placements per frame, resampled time series and plot specs) and only draws.
//
// For tests and scripts the page exposes window.caperReplay = {ready, webgl, playing, time,
// duration, frames} and mirrors the replay time in #replay-time[data-time]; body[data-ready] is set
// once everything is built.

import { initPlots } from './plots.js';
import { initReplay } from './replay.js';

function main() {
  const state = { ready: false, webgl: false, playing: false, time: 0, duration: 0, frames: 0 };
  window.caperReplay = state;
  const data = JSON.parse(document.getElementById('caper-data').textContent);
  const plots = initPlots(document.getElementById('plots'), data.plots, (t) => replay.seek(t));
  const replay = initReplay(document.getElementById('replay'), data, state, (t) => {
    plots.setTime(t);
  });
  state.ready = true;
  document.body.dataset.ready = '1';
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', main);
} else {
  main();
}
