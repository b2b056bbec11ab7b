# quadlab in production on one host (docs/deploy.md): PostgreSQL, two instances, Caddy (TLS), backups.
#   QUADLAB_DB_PASSWORD=… QUADLAB_HOSTNAME=lab.example.edu docker compose up -d --build
name: quadlab

x-quadlab: &quadlab
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: quadlab:latest
  restart: unless-stopped
  depends_on:
    db:
      condition: service_healthy
  environment:
    DATABASE_URL: postgresql+psycopg://quadlab:${QUADLAB_DB_PASSWORD:?set QUADLAB_DB_PASSWORD}@db:5432/quadlab
    QUADLAB_FORWARDED_ALLOW_IPS: "*"
    QUADLAB_FRAME_ANCESTORS: "'self' https://www.ilab-x.com"
    QUADLAB_SIM_TIMEOUT_S: "30"
    QUADLAB_MAX_BODY_BYTES: "1048576"
    QUADLAB_SAMPLE_BUDGET: "200000"
  expose:
    - "8000"

services:
  db:
    image: postgres:15
    restart: unless-stopped
    environment:
      POSTGRES_USER: quadlab
      POSTGRES_PASSWORD: ${QUADLAB_DB_PASSWORD:?set QUADLAB_DB_PASSWORD}
      POSTGRES_DB: quadlab
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U quadlab -d quadlab"]
      interval: 5s
      timeout: 3s
      retries: 20

  quadlab1:
    <<: *quadlab

  quadlab2:
    <<: *quadlab
    depends_on:
      quadlab1:
        condition: service_healthy

  proxy:
    image: caddy:2
    restart: unless-stopped
    depends_on:
      - quadlab1
      - quadlab2
    ports:
      - "80:80"
      - "443:443"
    environment:
      QUADLAB_HOSTNAME: ${QUADLAB_HOSTNAME:-localhost}
    volumes:
      - ./Caddyfile:/etc/caddy/Caddyfile:ro
      - caddy:/data

  backup:
    image: postgres:15
    restart: unless-stopped
    depends_on:
      db:
        condition: service_healthy
    environment:
      PGPASSWORD: ${QUADLAB_DB_PASSWORD:?set QUADLAB_DB_PASSWORD}
    volumes:
      - backups:/backups
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        while true; do
        pg_dump --format=custom -h db -U quadlab -d quadlab -f /backups/quadlab-$$(date +%F).dump;
        find /backups -name 'quadlab-*.dump' -mtime +30 -delete;
        sleep 86400; done

volumes:
  pgdata:
  caddy:
  backups:
