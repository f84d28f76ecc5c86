<sdf version="1.6"><model name="m"/></sdf>
