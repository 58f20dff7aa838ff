// Time-series plots with uPlot: one chart per plot spec, all on the run's common time grid. A
// vertical line follows the replay time; clicking a chart seeks the replay there.

import uPlot from 'uplot';

const kDash = { solid: [], dashed: [6, 4], dotted: [2, 3] };

function chartWidth(container) {
  const w = container.clientWidth || 600;
  return Math.max(320, Math.min(560, w - 16));
}

export function initPlots(container, spec, onSeek) {
  const charts = [];
  if (!spec || !spec.time || spec.time.length === 0) {
    container.insertAdjacentHTML('beforeend',
      '<p class="missing">No time series in this run (no simulation logs).</p>');
    return { setTime() {} };
  }
  const time = spec.time;
  const sync = uPlot.sync('caper');
  for (const plot of spec.plots) {
    const box = document.createElement('div');
    box.className = 'plot';
    box.id = 'plot-' + plot.id;
    container.appendChild(box);
    const series = [{ label: 't (s)' }];
    const columns = [time];
    for (const line of plot.lines) {
      const values = spec.series[line.key];
      if (!values) continue;
      series.push({
        label: line.label,
        stroke: line.color,
        width: line.width || 1.5,
        dash: kDash[line.dash || 'solid'],
        paths: line.step ? uPlot.paths.stepped({ align: 1 }) : undefined,
        spanGaps: false,
        points: { show: false },
      });
      columns.push(values);
    }
    for (const h of plot.hlines || []) {
      series.push({
        label: h.label, stroke: h.color || '#c00', width: 1, dash: [3, 3],
        points: { show: false },
      });
      columns.push(time.map(() => h.value));
    }
    const cursorLine = document.createElement('div');
    cursorLine.className = 'time-cursor';
    const options = {
      title: plot.title,
      width: chartWidth(container),
      height: 220,
      cursor: { sync: { key: sync.key }, drag: { x: true, y: false } },
      scales: plot.y_range
        ? { x: { time: false }, y: { range: () => plot.y_range } }
        : { x: { time: false } },
      axes: [{ label: 'time (s)' }, { label: plot.ylabel, size: 60 }],
      series,
      legend: { live: true },
    };
    const chart = new uPlot(options, columns, box);
    chart.over.appendChild(cursorLine);
    chart.over.addEventListener('click', () => {
      const left = chart.cursor.left;
      if (left != null && left >= 0) onSeek(chart.posToVal(left, 'x'));
    });
    charts.push({ chart, cursorLine });
  }
  function setTime(t) {
    for (const { chart, cursorLine } of charts) {
      const x = chart.valToPos(t, 'x');
      cursorLine.style.left = (Number.isFinite(x) ? x : -10) + 'px';
    }
  }
  setTime(time[0]);
  return { setTime };
}
