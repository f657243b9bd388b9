// The example course page's own script: it drives the two embedded demos through their
// postMessage API (protocol 1) and shows what they answer, and keeps the score of the embedded
// question from its answer messages. Written as a course author would, the safe way: each frame's address
// names this page's origin (parentOrigin), messages go to the frame's own origin (never '*'), the buttons wait
// for the demo's ready, what is shown is read from the demo's state, and each frame takes the height its content
// reports (resize).
'use strict';

const PREFIX = 'quaternion-explainer:';
let nextId = 1;

function frameById(id) {
  return document.getElementById(id);
}

// The origin a frame's page comes from: messages go to it only, and a message claiming to be from the frame must
// come from there too. A page opened from disk has the opaque origin "null", which postMessage cannot name.
function frameOrigin(frame) {
  return new URL(frame.src, location.href).origin;
}

function send(frame, message) {
  const origin = frameOrigin(frame);
  frame.contentWindow.postMessage({ ...message, id: nextId++ }, origin === 'null' ? '*' : origin);
}

function round(n) {
  return Math.round(n * 1000) / 1000;
}

function tries(n) {
  return n + (n === 1 ? ' try' : ' tries');
}

// An answer as the frame sends it: the text typed, the texts of several fields, the option's id, or the demo's
// parameters. Shown as text only, and cut short: it comes from another page.
function answerText(answer) {
  const value = (v) => (Array.isArray(v) ? '(' + v.join(', ') + ')' : v === undefined || v === null ? '—' : String(v));
  const text = answer !== null && typeof answer === 'object' ? Object.entries(answer).map(([k, v]) => k + ' = ' + value(v)).join(', ') : value(answer);
  return text.length > 120 ? text.slice(0, 119) + '…' : text;
}

function isAnswer(data) {
  return typeof data.question === 'string' && data.question.length <= 80 && typeof data.correct === 'boolean' && Number.isInteger(data.attempts) && data.attempts >= 0;
}

function describe(data) {
  if (data.type === PREFIX + 'error') return 'error: ' + data.message;
  if (data.type === PREFIX + 'answer') return data.question + (data.correct ? ' right' : ' wrong') + ' (' + tries(data.attempts) + '): ' + answerText(data.answer);
  const o = data.outputs || {};
  if (o.matrix) return 'matrix = [' + o.matrix.map(round).join(', ') + ']';
  if (o.w) return 'q = [' + o.q.map(round).join(', ') + '], w = [' + o.w.map(round).join(', ') + ']';
  return JSON.stringify(o);
}

document.addEventListener('click', (event) => {
  const button = event.target.closest('button[data-frame]');
  if (!button) return;
  const frame = frameById(button.dataset.frame);
  if (button.hasAttribute('data-get')) send(frame, { type: PREFIX + 'get' });
  else send(frame, { type: PREFIX + 'set', params: JSON.parse(button.dataset.set) });
});

// A frame's buttons wait for its demo to say it is ready.
for (const button of document.querySelectorAll('button[data-frame]')) button.disabled = true;

// Each frame gets its address here: with parentOrigin, the frame takes messages from this page's origin only and
// sends its own (answers included) to it only. Opened from disk, this page's origin is "null", which the frame accepts
// as parentOrigin=null.
for (const frame of document.querySelectorAll('iframe[data-embed]')) {
  const url = new URL(frame.dataset.embed, location.href);
  url.searchParams.set('parentOrigin', location.origin);
  frame.src = url.href;
}

// The score of each question: its tries, whether it was ever right, and the last answer.
const scores = new Map();

function scoreRow(id) {
  const existing = scores.get(id);
  if (existing) return existing.row;
  const row = document.createElement('tr');
  const name = document.createElement('th');
  name.scope = 'row';
  const code = document.createElement('code');
  code.textContent = id;
  name.append(code);
  row.append(name, document.createElement('td'), document.createElement('td'), document.createElement('td'));
  document.getElementById('scores-empty')?.remove();
  document.getElementById('scores').append(row);
  return row;
}

function recordAnswer(data) {
  const row = scoreRow(data.question);
  const correct = data.correct || (scores.get(data.question)?.correct ?? false);
  scores.set(data.question, { row, correct });
  const [, triesCell, rightCell, answerCell] = row.children;
  triesCell.textContent = String(data.attempts);
  rightCell.textContent = correct ? 'right' : 'not yet';
  answerCell.textContent = answerText(data.answer);
  document.getElementById('score-status').textContent = data.question + ': ' + (correct ? 'right' : 'not yet right') + ' after ' + tries(data.attempts);
}

window.addEventListener('message', (event) => {
  const data = event.data;
  if (!data || typeof data.type !== 'string' || !data.type.startsWith(PREFIX)) return;
  const frame = [...document.querySelectorAll('iframe')].find((f) => f.contentWindow === event.source && frameOrigin(f) === event.origin);
  if (!frame) return;
  // A frame says how tall its content is: it takes that height, as its height attribute (a page whose policy refuses
  // inline styles still allows that), so that it needs no scroll bar of its own. Not logged: it comes often.
  if (data.type === PREFIX + 'resize') {
    if (typeof data.height === 'number' && data.height > 0) frame.height = String(Math.ceil(data.height));
    return;
  }
  if (data.type === PREFIX + 'answer') {
    if (!isAnswer(data)) return;
    recordAnswer(data);
  }
  // The buttons wait for the demo: a message sent before its frame has loaded would be lost.
  if (data.type === PREFIX + 'ready') {
    for (const button of document.querySelectorAll(`button[data-frame="${frame.id}"]`)) button.disabled = false;
  }
  // What is shown is what the demo says: ready and state carry its outputs, error says what was refused.
  const out = document.getElementById('out-' + frame.id);
  if (out) out.textContent = describe(data);
  const item = document.createElement('li');
  item.textContent = frame.id + ' → ' + data.type.slice(PREFIX.length) + ': ' + describe(data);
  const log = document.getElementById('log');
  log.prepend(item);
  while (log.children.length > 12) log.lastElementChild.remove();
});
