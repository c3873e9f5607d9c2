// The WebSocket to mlab: JSON messages both ways, opened again after a loss (the
// run goes on; the page catches up from the scene, trails and reports it is sent).
// The token, when the console has one, comes from the page's own address (?token=).

export class Connection {
  constructor(onMessage, onState) {
    this.onMessage = onMessage;
    this.onState = onState;
    this.socket = null;
    this.retry_ms = 500;
    this.open();
  }

  url() {
    const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
    const token = new URLSearchParams(location.search).get('token');
    return `${scheme}//${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : '');
  }

  open() {
    this.onState('connecting');
    const socket = new WebSocket(this.url());
    this.socket = socket;
    socket.addEventListener('open', () => {
      this.retry_ms = 500;
      this.onState('connected');
    });
    socket.addEventListener('message', (e) => {
      let message;
      try { message = JSON.parse(e.data); } catch { return; }
      this.onMessage(message);
    });
    socket.addEventListener('close', () => {
      if (this.socket !== socket) return;
      this.onState('disconnected');
      setTimeout(() => this.open(), this.retry_ms);
      this.retry_ms = Math.min(5000, this.retry_ms * 2);
    });
  }

  // False when not connected (nothing is sent).
  send(message) {
    if (!this.socket || this.socket.readyState !== WebSocket.OPEN) return false;
    this.socket.send(JSON.stringify(message));
    return true;
  }
}
