# Build from the repository root: docker build -f services/segmenter/Dockerfile .
FROM python:3.11.7-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libgomp1 libusb-1.0-0 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.txt ./
COPY services/segmenter/requirements.in services/segmenter/
# The root lock pins every version; this service installs only its own subset.
RUN pip install --no-cache-dir -c requirements.txt -r services/segmenter/requirements.in
COPY pyproject.toml ./
COPY ovalgrasp ovalgrasp
COPY services services
COPY sim sim
RUN pip install --no-cache-dir --no-deps .
USER 10001
EXPOSE 50052 9090
CMD ["python", "-m", "segmenter.server", "--host", "0.0.0.0", "--port", "50052", "--metrics-port", "9090"]
