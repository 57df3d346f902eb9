# One Redis holds every session. AOF fsynced before each reply, so an acknowledged harvest
# step survives a restart of the pod (docs/deployment.md, Scale-out).
apiVersion: v1
kind: Service
metadata:
  name: redis
spec:
  clusterIP: None  # headless: the StatefulSet's pod is redis-0.redis
  selector:
    app: glseqnet-redis
  ports:
    - name: redis
      port: 6379
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: redis
spec:
  serviceName: redis
  replicas: 1
  selector:
    matchLabels:
      app: glseqnet-redis
  template:
    metadata:
      labels:
        app: glseqnet-redis
    spec:
      containers:
        - name: redis
          image: redis:7.2
          args: ["--appendonly", "yes", "--appendfsync", "always", "--save", ""]
          ports:
            - name: redis
              containerPort: 6379
          readinessProbe:
            exec:
              command: ["redis-cli", "ping"]
            periodSeconds: 5
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
          volumeMounts:
            - name: data
              mountPath: /data
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 1Gi
