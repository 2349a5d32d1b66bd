// When the daemon has API tokens, every /v1 request needs one: on a 401 the page asks for it
// once (a dialog), keeps it in this browser's localStorage, and redraws the page with it.
import { setToken, setUnauthorizedHandler } from './api.js';

export function installTokenPrompt(onToken) {
  const dialog = document.getElementById('token-dialog');
  const form = document.getElementById('token-form');
  const input = document.getElementById('token-input');
  const reason = document.getElementById('token-reason');
  setUnauthorizedHandler(message => {
    if (dialog.open) return;
    reason.textContent = message;
    input.value = '';
    dialog.showModal();
  });
  form.addEventListener('submit', () => {
    setToken(input.value.trim());
    onToken();
  });
}
