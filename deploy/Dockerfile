# quadlab: the service and the built front end in one image (docs/deploy.md).
# Build from the repository root: docker build -f deploy/Dockerfile -t quadlab .
FROM node:20-bookworm-slim AS web
WORKDIR /src/web
COPY web/package.json web/package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY web/ ./
RUN npm run build

FROM python:3.11-slim-bookworm
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1
WORKDIR /app
COPY requirements.lock pyproject.toml ./
RUN pip install --no-cache-dir uv && uv pip install --system --no-cache -r requirements.lock
COPY src/ src/
RUN uv pip install --system --no-cache --no-deps -e .
COPY --from=web /src/web/dist web/dist
RUN useradd --system --home /app quadlab && mkdir -p /app/data && chown quadlab /app/data
USER quadlab
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=3s CMD python -c "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health').status != 200)"
CMD ["quadlab", "serve", "--host", "0.0.0.0", "--port", "8000"]
