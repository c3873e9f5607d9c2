// The operator's actions in the words mlab takes (docs/operator.md): the page sends
// each as {"type":"action","id":N,"text":"..."}, and mlab answers
// {"type":"reply","id":N,"ok":true|false,"reason":"..."} once it has carried the
// action out or refused it.

// A number in few characters: at most `digits` decimals, no trailing zeros.
export function number(x, digits = 3) {
  const s = Number(x).toFixed(digits);
  return String(Number(s));
}

// A trait or key as one word, quoted when it holds anything but letters, digits, _ - .
export function word(name) {
  return /^[A-Za-z0-9_.\-]+$/.test(name) ? name : `"${name.replace(/"/g, '')}"`;
}

const unitPart = (unit) => (unit ? ` unit ${word(unit)}` : '');

export const joystick = (east, north, unit) => `joystick ${number(east)} ${number(north)}${unitPart(unit)}`;
// The same push as a compass heading (0 north, 90 east) and a speed: a Hummer's
// operator's words (a full push is kJoystickFullScaleMph, 10 mph).
export const FULL_SCALE_MPH = 10;
export function joystickHeading(east, north, unit) {
  const heading = ((Math.atan2(east, north) * 180) / Math.PI + 360) % 360;
  const mph = Math.min(1, Math.hypot(east, north)) * FULL_SCALE_MPH;
  return `joystick heading ${number(heading, 1)} speed ${number(mph, 2)}${unitPart(unit)}`;
}
export const joystickOff = (unit) => `joystick off${unitPart(unit)}`;
export const personality = (trait, value) => `personality ${word(trait)} ${number(value)}`;
export const param = (key, value, robot) =>
  `param ${word(key)} ${number(value, 6)}${robot === undefined || robot === '' || robot < 0 ? '' : ` robot ${robot}`}`;

// Sends actions and matches the replies to them.
export class ActionSender {
  constructor(connection, onReply) {
    this.connection = connection;
    this.onReply = onReply;  // (text, ok, reason)
    this.next = 1;
    this.pending = new Map();
  }

  send(text) {
    const id = this.next++;
    if (!this.connection.send({ type: 'action', id, text })) {
      this.onReply(text, false, 'not connected');
      return;
    }
    this.pending.set(id, text);
  }

  reply(message) {
    const text = this.pending.get(message.id) ?? message.text ?? '';
    this.pending.delete(message.id);
    this.onReply(text, message.ok, message.reason || '');
  }
}
