import './ui/styles.css';
import { startApp } from './ui/shell/app';

const root = document.getElementById('app');
if (root) startApp(root);
