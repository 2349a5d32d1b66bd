# docker compose -f docker/compose.yaml up -d   then   GHOSTFLOW_URL=http://127.0.0.1:8787 ghostflow list
services:
  ghostflowd:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "127.0.0.1:8787:8787"
    volumes:
      - ghostflow-data:/data
    restart: unless-stopped
volumes:
  ghostflow-data:
