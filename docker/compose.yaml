# docker compose -f docker/compose.yaml up -d
# docker compose -f docker/compose.yaml exec ghostflowd ghostflowd token create --data /data --user NAME
# GHOSTFLOW_URL=http://127.0.0.1:8787 GHOSTFLOW_TOKEN=<the printed token> ghostflow list
# Published on the host's loopback only: to serve other machines, put a TLS-terminating proxy in
# front (docs/operations.md#tls-through-a-reverse-proxy) rather than publishing 8787 on every interface.
services:
  ghostflowd:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    user: "10001:10001"  # the image's ghostflow user: never root, even if the image is rebuilt without USER
    # An init as PID 1 reaps and forwards signals; the daemon is its child.
    init: true
    # docker stop's SIGTERM makes the daemon finish its answers (up to 10 s) and checkpoint every
    # running job before it exits; SIGKILL comes only after this.
    stop_grace_period: 2m
    ports:
      - "127.0.0.1:8787:8787"
    volumes:
      - ghostflow-data:/data
    restart: unless-stopped
volumes:
  ghostflow-data:
