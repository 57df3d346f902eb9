# Three replicas of the service behind nginx, sharing sessions in one Redis.
#   docker compose -f deploy/compose.yaml up --build   (GLSEQ_API_KEY must be set: 16+ chars)
# Not run on the development machines (no container engine); tests/test_deploy.py checks
# that it parses and points at the service's real routes and port.
name: glseqnet

services:
  redis:
    image: redis:7.2
    networks: [glseq]
    # AOF fsynced before each reply: a step the service acknowledged survives a crash or
    # restart of Redis (docs/deployment.md, Scale-out). No RDB snapshots: the AOF is the data.
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "always", "--save", ""]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 2s
      retries: 5

  api:
    build:
      context: ..
    deploy:
      replicas: 3
    environment:
      GLSEQ_SESSION_STORE: redis://redis:6379/0
      GLSEQ_API_KEY: ${GLSEQ_API_KEY:?set GLSEQ_API_KEY (16 or more characters)}
      # The per-client session cap counts the robot's address as nginx forwards it, taken
      # from nginx (lb, its fixed address below) only: trusting every peer ("*") let a client
      # name itself in X-Forwarded-For and open sessions past its cap (docs/deployment.md).
      FORWARDED_ALLOW_IPS: "172.30.0.10"
    command: ["python", "-m", "service", "--host", "0.0.0.0", "--port", "8000"]
    networks: [glseq]
    expose:
      - "8000"
    depends_on:
      redis:
        condition: service_healthy
    healthcheck:
      test:
        - CMD
        - python
        - -c
        - "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=2).status != 200)"
      interval: 10s
      timeout: 3s
      start_period: 20s
      retries: 3

  lb:
    image: nginx:1.27
    volumes:
      - ./nginx.conf:/etc/nginx/nginx.conf:ro
    ports:
      - "8000:80"
    networks:
      glseq:
        ipv4_address: 172.30.0.10  # the one address api trusts for X-Forwarded-For
    depends_on:
      - api

networks:
  glseq:
    ipam:
      config:
        - subnet: 172.30.0.0/24

volumes:
  redis-data:
