// The page's router: #/ lists the jobs, #/jobs/ID shows one, #/sweeps/ID a sweep, #/submit the
// form. Each page returns a function that stops its polling when the user leaves it.
import { api } from './api.js';
import { renderJob } from './job_page.js';
import { renderJobs } from './jobs_page.js';
import { renderSubmit } from './submit_page.js';
import { renderSweep } from './sweep_page.js';
import { installTokenPrompt } from './token_prompt.js';

const root = document.getElementById('app');
let stopPage = () => {};

function route() {
  stopPage();
  const hash = location.hash.replace(/^#\/?/, '');
  let m;
  let stop;
  if ((m = /^jobs\/(\d+)$/.exec(hash))) stop = renderJob(root, m[1]);
  else if ((m = /^sweeps\/(\d+)$/.exec(hash))) stop = renderSweep(root, m[1]);
  else if (hash === 'submit') stop = renderSubmit(root);
  else stop = renderJobs(root);
  stopPage = typeof stop === 'function' ? stop : () => {};
}

async function showDaemon() {
  const status = document.getElementById('daemon-status');
  try {
    const h = await api('/v1/health');
    status.textContent = `ghostflowd ${h.version} · ${h.running} running, ${h.queued} queued`;
  } catch (e) {
    status.textContent = 'daemon: ' + e.message;
  }
}

installTokenPrompt(route);
window.addEventListener('hashchange', route);
route();
showDaemon();
setInterval(showDaemon, 5000);
