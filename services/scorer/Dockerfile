# Build from the repository root: docker build -f services/scorer/Dockerfile .
FROM python:3.11.7-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.txt ./
COPY services/scorer/requirements.in services/scorer/
# The root lock pins every version; this service installs only its own subset.
RUN pip install --no-cache-dir -c requirements.txt -r services/scorer/requirements.in
COPY pyproject.toml ./
COPY ovalgrasp ovalgrasp
COPY services services
COPY sim sim
RUN pip install --no-cache-dir --no-deps .
USER 10001
EXPOSE 50054 9090
CMD ["python", "-m", "scorer.server", "--host", "0.0.0.0", "--port", "50054", "--metrics-port", "9090"]
