# More replicas when the model keeps their CPUs busy (a ranking is CPU-bound).
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: glseqnet
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: glseqnet
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
